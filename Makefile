# pkmflex: every target sets up what it needs, so each works on a fresh clone.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed-stamp
OUT    ?= out

.PHONY: venv generate check-generated test test-long mutation bench reproduce notebooks clean

venv: $(STAMP)

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install -q --upgrade pip
	$(BIN)/python -m pip install -q -e '.[test,derive,plot,notebooks,bench]'
	touch $(STAMP)

## generate: re-derive Eqs. 1-50 and emit the kernels and the paper audit into generated/
generate: venv
	PYTHONHASHSEED=0 $(BIN)/python -m derive generated

## check-generated: regenerate into a temporary folder (removed afterwards); fail on any difference
check-generated: venv
	PYTHONHASHSEED=0 $(BIN)/python -m derive --check generated

## test: the whole test suite (with check-generated; tests/test_notebooks.py executes every notebook)
test: venv check-generated
	PKMFLEX_ROOT=$(CURDIR) $(BIN)/python -m pytest -q tests

## test-long: the property tests with a longer hypothesis profile
test-long: venv
	HYPOTHESIS_PROFILE=long $(BIN)/python -m pytest -q tests

## mutation: plausible bugs, each in a copy of the repository, run against their tests (not in test)
mutation: venv
	$(BIN)/python tools/mutation.py

## bench: the benchmark suite; writes benchmarks/RESULTS.md
bench: venv
	$(BIN)/python -m benchmarks.run

## reproduce: the paper's Section 4 (Figs. 2-8, CSVs, summary) into $(OUT)/
reproduce: venv
	$(BIN)/pkmflex reproduce --out $(OUT)

## notebooks: render the notebooks (jupytext scripts) to executed .ipynb files in notebooks/
notebooks: venv
	PKMFLEX_ROOT=$(CURDIR) $(BIN)/python tests/test_notebooks.py notebooks

clean:
	rm -rf $(VENV) .pytest_cache .hypothesis generated/__pycache__ $(OUT)
