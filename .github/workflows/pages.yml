# Build the textbook, run every test against it, and publish site/ to GitHub Pages.
# Documented in docs/instructors/hosting.md. Turn on with Settings -> Pages -> Source:
# "GitHub Actions". A failing test or a build warning stops the deployment.
#
# The job runs in a Debian container because the browser tests use Debian's chromium and
# chromium-driver (/usr/bin/chromium, /usr/bin/chromedriver), Java (Nu Html Checker), nodejs
# (build-time KaTeX) and the pinned npm checkers, which scripts/system-deps.sh (called by .ci/run
# and by make test) installs.
name: Book

on:
  push:
    branches: [main]
  pull_request:
  workflow_dispatch:

permissions:
  contents: read

concurrency:
  group: pages-${{ github.ref }}
  cancel-in-progress: true

jobs:
  build:
    runs-on: ubuntu-latest
    container: debian:bookworm
    env:
      SOURCE_DATE_EPOCH: "1700000000"
      NO_MKDOCS_2_WARNING: "1"
    steps:
      - name: Tools the checkout and the venv need
        run: |
          apt-get update -qq
          apt-get install -y -qq --no-install-recommends git ca-certificates python3 python3-venv make
      - uses: actions/checkout@v4
      - name: "Test: the one CI entry point (installs chromium, strict build, every test)"
        run: bash .ci/run
      - name: Build the site for Pages (strict, with absolute canonical URLs)
        run: |
          SITE_URL="https://${GITHUB_REPOSITORY_OWNER}.github.io/${GITHUB_REPOSITORY#*/}/" \
            .venv/bin/mkdocs build --strict
      - name: Keep the browser screenshots
        if: always()
        uses: actions/upload-artifact@v4
        with:
          name: test-artifacts
          path: test-artifacts/
          if-no-files-found: ignore
      - uses: actions/upload-pages-artifact@v3
        if: github.event_name != 'pull_request'
        with:
          path: site

  deploy:
    if: github.event_name != 'pull_request' && github.ref == 'refs/heads/main'
    needs: build
    runs-on: ubuntu-latest
    permissions:
      pages: write
      id-token: write
    environment:
      name: github-pages
      url: ${{ steps.deployment.outputs.page_url }}
    steps:
      - id: deployment
        uses: actions/deploy-pages@v4
