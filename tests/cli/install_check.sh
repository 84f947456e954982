#!/bin/bash
# What `cmake --install` puts where man and bash-completion look for it (GNUInstallDirs):
# bin/boidloop, share/man/man1/boidloop.1 and share/bash-completion/completions/boidloop, and the
# viewer's page in share/boidloop/web, which the installed `boidloop view` serves. Both
# help files must name every command that `boidloop --help` lists, bash -n must accept the
# completion script, and groff (where installed) must format the man page without a warning.
# Usage: install_check.sh CMAKE BUILD_DIR PREFIX
set -euo pipefail
cmake=$1 build=$2 prefix=$3

rm -rf "$prefix"
"$cmake" --install "$build" --prefix "$prefix" > /dev/null
exe="$prefix/bin/boidloop"
man="$prefix/share/man/man1/boidloop.1"
completion="$prefix/share/bash-completion/completions/boidloop"
for f in "$exe" "$man" "$completion"; do
  [[ -s $f ]] || { echo "FAIL: cmake --install left no $f"; exit 1; }
done

# The commands, from the help text itself: the lines under "Subcommands:".
mapfile -t commands < <("$exe" --help | awk '/^Subcommands:$/ {on = 1; next} on && /^  [a-z]/ {print $1} on && /^$/ {on = 0}')
(( ${#commands[@]} >= 7 )) || { echo "FAIL: --help lists ${#commands[@]} commands"; exit 1; }

bash -n "$completion" || { echo "FAIL: bash -n refuses $completion"; exit 1; }
for c in "${commands[@]}"; do
  grep -q "^\.SS $c\$" "$man" || { echo "FAIL: the man page has no section for '$c'"; exit 1; }
  grep -q "^    $c) words=" "$completion" ||
    { echo "FAIL: the completion has no case for '$c'"; exit 1; }
done
# Completing after `boidloop ` offers exactly the commands (and --help, --version).
reply=$(bash -c 'source "$1"; COMP_WORDS=(boidloop ""); COMP_CWORD=1; _boidloop; echo "${COMPREPLY[*]}"' _ "$completion")
for c in "${commands[@]}"; do
  [[ " $reply " == *" $c "* ]] || { echo "FAIL: 'boidloop <TAB>' does not offer '$c': $reply"; exit 1; }
done

if command -v groff > /dev/null; then
  warnings=$(groff -man -Tutf8 -ww -z "$man" 2>&1)
  [[ -z $warnings ]] || { echo "FAIL: groff warns on the man page: $warnings"; exit 1; }
fi
# The viewer, where the build has one: the page under share/boidloop/web, which the installed
# `boidloop view` serves by default (not the build tree's).
web="$prefix/share/boidloop/web"
if [[ -f $build/web/index.html ]]; then
  for f in index.html boidloop.js sim_worker.js engine_service.js sim.js; do
    [[ -s $web/$f ]] || { echo "FAIL: cmake --install left no $web/$f"; exit 1; }
  done
  "$exe" view --port 0 > "$prefix/view.out" 2>&1 &
  server=$!
  for _ in $(seq 100); do [[ -s $prefix/view.out ]] && break; sleep 0.1; done
  kill "$server" 2> /dev/null || true
  wait "$server" 2> /dev/null || true
  served=$(head -1 "$prefix/view.out")
  [[ $served == "boidloop view: serving $web on http://127.0.0.1:"* ]] ||
    { echo "FAIL: the installed boidloop view does not serve $web: $served"; exit 1; }
fi
echo "installed: $exe, $man, $completion, $web (${#commands[@]} commands: ${commands[*]})"
