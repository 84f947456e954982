// A reader of the TOML that boidloop writes: [table] headers, key = number | "string" | true |
// false, comments and blank lines. Anything else is an error naming the line. Classic script
// (the page must work opened from disk, where browsers refuse ES modules); also a CommonJS module
// for node.
(function (root) {
  'use strict';

  // The value text of one line (comment removed) as a JS value, or an Error.
  function parseValue(text, where) {
    if (text.startsWith('"')) {
      let out = '';
      for (let i = 1; i < text.length; ++i) {
        const c = text[i];
        if (c === '\\') {
          const n = text[++i];
          const map = { '"': '"', '\\': '\\', n: '\n', t: '\t', r: '\r' };
          if (!(n in map)) throw new Error(`${where}: unsupported escape \\${n}`);
          out += map[n];
        } else if (c === '"') {
          if (text.slice(i + 1).trim() !== '') throw new Error(`${where}: text after the string`);
          return out;
        } else {
          out += c;
        }
      }
      throw new Error(`${where}: unterminated string`);
    }
    if (text === 'true') return true;
    if (text === 'false') return false;
    const number = text.replace(/_/g, '');
    if (/^[+-]?(\d+(\.\d+)?([eE][+-]?\d+)?|inf|nan)$/.test(number)) {
      if (/inf$/.test(number)) return number.startsWith('-') ? -Infinity : Infinity;
      if (/nan$/.test(number)) return NaN;
      return Number(number);
    }
    throw new Error(`${where}: cannot read the value '${text}'`);
  }

  // The line without its comment (a # outside a string).
  function stripComment(line) {
    let inString = false;
    for (let i = 0; i < line.length; ++i) {
      const c = line[i];
      if (c === '\\' && inString) ++i;
      else if (c === '"') inString = !inString;
      else if (c === '#' && !inString) return line.slice(0, i);
    }
    return line;
  }

  /// { table: { key: value } } from the text; throws an Error naming the line on bad input.
  function parse(text) {
    const tables = {};
    let table = null;
    text.split(/\r?\n/).forEach((raw, i) => {
      const where = `line ${i + 1}`;
      const line = stripComment(raw).trim();
      if (line === '') return;
      const header = line.match(/^\[\s*([A-Za-z0-9_-]+)\s*\]$/);
      if (header) {
        table = header[1];
        if (tables[table]) throw new Error(`${where}: table [${table}] appears twice`);
        tables[table] = {};
        return;
      }
      const assign = line.match(/^([A-Za-z0-9_-]+)\s*=\s*(.+)$/);
      if (!assign) throw new Error(`${where}: expected [table] or key = value, got '${line}'`);
      if (table === null) throw new Error(`${where}: key '${assign[1]}' before any [table]`);
      if (assign[1] in tables[table]) throw new Error(`${where}: key '${assign[1]}' appears twice`);
      tables[table][assign[1]] = parseValue(assign[2].trim(), where);
    });
    return tables;
  }

  /// The values of a boidloop config as {key: value}, checked against the key table of the
  /// engine (name, table, type): unknown tables and keys, keys in the wrong table, and values of
  /// the wrong type are errors naming them.
  function configValues(text, keys) {
    const tables = parse(text);
    const byName = new Map(keys.map((k) => [k.name, k]));
    const out = {};
    for (const [table, entries] of Object.entries(tables)) {
      if (!['model', 'run', 'analysis'].includes(table))
        throw new Error(`unknown table [${table}]: the tables are [model], [run] and [analysis]`);
      for (const [name, value] of Object.entries(entries)) {
        const spec = byName.get(name);
        if (!spec) throw new Error(`unknown key '${name}' in [${table}]`);
        if (spec.table !== table)
          throw new Error(`key '${name}' belongs in [${spec.table}], not [${table}]`);
        const stringy = spec.type === 'choice' || spec.type === 'text';
        if (stringy ? typeof value !== 'string' : typeof value !== 'number')
          throw new Error(`${name} = ${JSON.stringify(value)}: must be ` +
                          (spec.type === 'choice' ? `one of ${spec.choices}`
                            : stringy ? 'a string' : 'a number'));
        if (spec.type === 'integer' && !Number.isInteger(value))
          throw new Error(`${name} = ${value}: must be an integer`);
        out[name] = value;
      }
    }
    return out;
  }

  const api = { parse, configValues };
  if (typeof module !== 'undefined' && module.exports) module.exports = api;
  else root.boidloopToml = api;
})(this);
