"""Signatures that inspect reads, for the compiled functions and methods.

pybind11 puts a function's signature into the first line of its docstring
("run(self: Simulation, t: Optional[float] = None, *, steps: ...) -> None") but gives it no
__signature__ or __text_signature__, so inspect.signature, help() and notebook tooltips fail on
it. expose() replaces each compiled callable of a class or module with a thin Python function
that calls it and carries the parsed signature and the rest of the docstring. The names and
defaults are those of the py::arg declarations, so the signature cannot drift from the binding.
"""

import ast
import functools
import inspect
import types

_KINDS = inspect.Parameter


class _Default:
    """A default that is not a Python literal (an object's repr), shown as pybind11 shows it."""

    def __init__(self, text):
        self.text = text

    def __repr__(self):
        return self.text


def _unquoted(text, start=0):
    """(index, character) of each character of `text` from `start` outside quotes, the quotes
    themselves left out."""
    quote = None
    for i in range(start, len(text)):
        ch = text[i]
        if quote:
            if ch == quote:
                quote = None
        elif ch in "'\"":
            quote = ch
        else:
            yield i, ch


def _split_top_level(text, sep=","):
    """`text` split at each `sep` that is outside brackets, quotes and the <...> of a repr."""
    parts, depth, start = [], 0, 0
    for i, ch in _unquoted(text):
        if ch in "([{<":
            depth += 1
        elif ch in ")]}>":
            depth -= 1
        elif ch == sep and depth == 0:
            parts.append(text[start:i])
            start = i + 1
    parts.append(text[start:])
    return [p.strip() for p in parts if p.strip()]


def _closing_paren(text, open_at):
    depth = 0
    for i, ch in _unquoted(text, open_at):
        if ch in "([{":
            depth += 1
        elif ch in ")]}":
            depth -= 1
            if depth == 0:
                return i
    raise ValueError(f"unbalanced signature line: {text}")


def _type(text):
    """A type as users import it: the compiled module's classes are boidloop's."""
    return text.strip().replace("boidloop._boidloop.", "boidloop.")


def _default(text):
    try:
        return ast.literal_eval(text)
    except (ValueError, SyntaxError):
        return _Default(text)


def _parameter(text, kind):
    """One parameter of a pybind11 signature line: "name: type = default", "*args", ..."""
    if text.startswith("**"):
        return inspect.Parameter(text[2:].split(":")[0].strip(), _KINDS.VAR_KEYWORD)
    if text.startswith("*"):
        return inspect.Parameter(text[1:].split(":")[0].strip(), _KINDS.VAR_POSITIONAL)
    head = text.split(" = ")[0]
    name, _, rest = text.partition(":") if ":" in head else (head, "", text[len(head):])
    # A type never holds " = ", so the first one starts the default (whose repr may hold more).
    annotation, default = rest, inspect.Parameter.empty
    if " = " in rest:
        annotation, _, value = rest.partition(" = ")
        default = _default(value.strip())
    annotation = _type(annotation) or inspect.Parameter.empty
    return inspect.Parameter(name.strip(), kind, default=default, annotation=annotation)


def parse(doc):
    """(Signature, the docstring after the signature line) of a pybind11 docstring, or None
    when it has no signature line."""
    if not doc:
        return None
    line, _, rest = doc.partition("\n")
    open_at = line.find("(")
    if open_at <= 0 or not line[:open_at].isidentifier():
        return None
    close_at = _closing_paren(line, open_at)
    params, kind = [], _KINDS.POSITIONAL_OR_KEYWORD
    for part in _split_top_level(line[open_at + 1:close_at]):
        if part == "/":
            params = [p.replace(kind=_KINDS.POSITIONAL_ONLY) for p in params]
            continue
        if part == "*":
            kind = _KINDS.KEYWORD_ONLY
            continue
        p = _parameter(part, kind)
        if p.kind == _KINDS.VAR_POSITIONAL:
            kind = _KINDS.KEYWORD_ONLY
        params.append(p)
    ret = line[close_at + 1:].strip()
    ret = _type(ret[2:]) if ret.startswith("->") else inspect.Signature.empty
    return inspect.Signature(params, return_annotation=ret), rest.strip()


def _is_compiled(obj):
    return isinstance(obj, types.BuiltinFunctionType)


def _wrapper(compiled, signature, doc, name, qualname, module):
    @functools.wraps(compiled, assigned=(), updated=())
    def call(*args, **kwargs):
        return compiled(*args, **kwargs)

    call.__name__, call.__qualname__, call.__module__ = name, qualname, module
    call.__signature__ = signature
    call.__doc__ = doc
    return call


def _wrap(compiled, name, qualname, module):
    parsed = parse(compiled.__doc__)
    if parsed is None:  # overloaded, or no signature line: leave it as it is
        return None
    signature, doc = parsed
    return _wrapper(compiled, signature, doc, name, qualname, module)


def expose_class(cls, module):
    """Gives every compiled method of `cls` (public ones, __init__ and the usual dunders) a
    signature."""
    for name, raw in list(vars(cls).items()):
        if name.startswith("_") and name not in ("__init__", "__call__", "__getitem__", "__len__"):
            continue
        # pybind11 keeps a static method in a staticmethod, a method in an instancemethod.
        compiled, wrap_as = getattr(raw, "__func__", raw), None
        if isinstance(raw, staticmethod):
            wrap_as = staticmethod
        if not _is_compiled(compiled):
            continue
        new = _wrap(compiled, name, f"{cls.__name__}.{name}", module)
        if new is not None and name == "__init__" and not new.__doc__:
            new.__doc__ = cls.__doc__  # the class says how to make one
        if new is not None:
            setattr(cls, name, wrap_as(new) if wrap_as else new)


def expose_module(mod, module_name):
    """Gives every compiled function of the module `mod` a signature."""
    for name, obj in list(vars(mod).items()):
        if not name.startswith("_") and _is_compiled(obj):
            new = _wrap(obj, name, name, module_name)
            if new is not None:
                setattr(mod, name, new)


def exception_signature(cls):
    """The signature of an exception class: one message."""
    cls.__signature__ = inspect.Signature(
        [inspect.Parameter("message", _KINDS.POSITIONAL_ONLY, annotation="str")])


def expose_function(fn, module_name):
    """`fn` with a signature (itself when it is not compiled or has no signature line)."""
    if not _is_compiled(fn):
        return fn
    return _wrap(fn, fn.__name__, fn.__name__, module_name) or fn
