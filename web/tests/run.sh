#!/usr/bin/env bash
# The browser tests as ctest runs them: playwright-core installed from package-lock.json (npm ci)
# when web/node_modules lacks that version, then every test file under web/tests.
set -euo pipefail
cd "$(dirname "$0")/.."
want=$(node -p "require('./package-lock.json').packages['node_modules/playwright-core'].version")
have=$(node -p "try { require('./node_modules/playwright-core/package.json').version } catch (e) { '' }")
if [ "$want" != "$have" ]; then
  npm ci --no-audit --no-fund
fi
exec node --test tests/
