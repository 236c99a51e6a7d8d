# Two entry points for a fresh machine (see README):
#   make serve  -> set up, build and serve the textbook on http://127.0.0.1:8000
#   make test   -> set up and run every test (what CI runs)
PY ?= python3
export NO_MKDOCS_2_WARNING := 1
VENV ?= .venv
BIN := $(VENV)/bin

.PHONY: setup system-deps serve build test lint bench lighthouse clean pdf

$(BIN)/python:
	$(PY) -m venv $(VENV)

setup: $(BIN)/python
	$(BIN)/pip install -q --disable-pip-version-check -e '.[docs,test]'

# Chromium, its driver, Java, Node and the pinned npm checkers (axe-core, vnu-jar): see the script.
system-deps:
	bash scripts/system-deps.sh

serve: setup
	@command -v node >/dev/null 2>&1 || bash scripts/system-deps.sh
	$(BIN)/mkdocs serve --dev-addr 127.0.0.1:8000

build: setup
	@command -v node >/dev/null 2>&1 || bash scripts/system-deps.sh
	$(BIN)/mkdocs build --strict

# The whole book as one PDF (lectures, appendices, answers; page numbers, contents):
# builds the book and prints docs/print.md with headless Chromium -> build/fourbar-book.pdf
pdf: setup
	@command -v node >/dev/null 2>&1 || bash scripts/system-deps.sh
	$(BIN)/python scripts/book_pdf.py

lint: setup
	$(BIN)/ruff check fourbar tests scripts

test: setup system-deps
	$(BIN)/ruff check fourbar tests scripts
	$(BIN)/python -m pytest -n 2 -q

bench: $(BIN)/python
	$(BIN)/pip install -q --disable-pip-version-check -e '.[docs,test,bench]'
	$(BIN)/python scripts/bench.py

# Lighthouse (pinned in scripts/tools/package.json) in headless Chromium over the home page and
# every lecture, mobile and desktop: build/lighthouse/report.{json,md} (a report, no assert)
lighthouse: build system-deps
	$(BIN)/python scripts/lighthouse.py site

clean:
	rm -rf site site-instructor .cache build .tools
