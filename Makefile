# lognav: `make demo` and `make test` each set up .venv on a fresh clone (torch 2.13.0 CPU first).
PY ?= python3.11
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: demo test lint bench clean

$(STAMP): pyproject.toml
	test -x $(BIN)/python || $(PY) -m venv $(VENV)
	$(BIN)/pip install -q --upgrade pip
	$(BIN)/pip install -q torch==2.13.0
	$(BIN)/pip install -q -e '.[dev]'
	touch $(STAMP)

demo: $(STAMP)
	$(BIN)/lognav reproduce --episodes 2 --sampled --out demo

test: $(STAMP)
	$(BIN)/ruff check .
	$(BIN)/pytest

lint: $(STAMP)
	$(BIN)/ruff check . && $(BIN)/ruff format --check .

bench: $(STAMP)
	$(BIN)/lognav bench sim --scenario circle2
	$(BIN)/lognav bench sim --scenario env_a_crowd
	$(BIN)/lognav bench sensing

clean:
	rm -rf $(VENV) demo build *.egg-info src/*.egg-info
