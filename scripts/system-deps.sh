#!/usr/bin/env bash
# Everything the test suite needs beyond Python, on a fresh Debian machine, idempotently:
#   Debian: chromium, chromium-driver (browser tests), default-jre-headless (Nu Html Checker),
#           nodejs (build-time KaTeX), npm (the checkers below), poppler-utils (PDF text), make
#   npm:    axe-core, vnu-jar and lighthouse at the versions pinned in scripts/tools/package.json, into
#           .tools/node_modules (project-local; nothing global; --ignore-scripts: vnu-jar's
#           postinstall would fetch a JDK from GitHub, Debian's Java is used instead)
# Called by `make test` and by .ci/run; returns at once when everything is present.
# Without root (and no sudo) it only reports what is missing.
set -euo pipefail
cd "$(dirname "$0")/.."
export DEBIAN_FRONTEND=noninteractive

need=()
have() { command -v "$1" >/dev/null 2>&1; }
have chromium || need+=(chromium)
have chromedriver || need+=(chromium-driver)
have java || need+=(default-jre-headless)
have node || need+=(nodejs)
have npm || need+=(npm)
have pdftotext || need+=(poppler-utils)
have make || need+=(make)
if ((${#need[@]})); then
  sudo=""
  if [ "$(id -u)" != 0 ]; then
    if have sudo; then sudo="sudo"; else
      echo "system-deps: missing ${need[*]} (run this script as root to install them)" >&2
      exit 1
    fi
  fi
  echo "system-deps: installing ${need[*]}" >&2
  $sudo apt-get update -qq
  $sudo apt-get install -y -qq --no-install-recommends "${need[@]}" >/dev/null
fi

# npm checkers, reinstalled only when the pins change
stamp=.tools/package.json
if ! cmp -s scripts/tools/package.json "$stamp" || [ ! -f .tools/node_modules/axe-core/axe.min.js ] \
    || [ ! -f .tools/node_modules/vnu-jar/build/dist/vnu.jar ] \
    || [ ! -f .tools/node_modules/lighthouse/cli/index.js ]; then
  mkdir -p .tools
  cp scripts/tools/package.json "$stamp"
  echo "system-deps: npm install (axe-core, vnu-jar, lighthouse) into .tools/" >&2
  (cd .tools && npm install --ignore-scripts --no-audit --no-fund --no-save --omit=dev --loglevel=error >/dev/null)
fi
