# pkmflex: every target sets up what it needs, so each works on a fresh clone.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed-stamp
# pkmflex with the extra `all` only: what `make reproduce` needs
RUN_STAMP := $(VENV)/.run-stamp
LOG    := $(VENV)/install.log
DEV_EXTRAS := [test,derive,plot,io,notebooks,bench,lint,docs]
RUN_EXTRAS := [all]
OUT    ?= out

.PHONY: venv venv-run generate check-generated lint test test-long mutation bench reproduce notebooks docs clean

venv: $(STAMP)

venv-run: $(RUN_STAMP)

# pip's own messages go to $(LOG); on a failure its last lines are shown
define pip_install
	@test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	@echo "installing pkmflex$(1) into $(VENV)/ (a few minutes the first time; log: $(LOG))"
	@$(BIN)/python -m pip install --upgrade pip > $(LOG) 2>&1 \
	  && $(BIN)/python -m pip install -e '.$(1)' >> $(LOG) 2>&1 \
	  || { tail -n 20 $(LOG); echo "installation failed: see $(LOG)"; exit 1; }
endef

$(STAMP): pyproject.toml
	$(call pip_install,$(DEV_EXTRAS))
	@touch $(STAMP) $(RUN_STAMP)

$(RUN_STAMP): pyproject.toml
	$(call pip_install,$(RUN_EXTRAS))
	@touch $(RUN_STAMP)

## docs: build the documentation site into site/ (MkDocs + mkdocstrings, offline, warnings as errors)
docs: venv
	$(BIN)/mkdocs build --strict --site-dir site

## generate: re-derive Eqs. 1-50 and emit the kernels and the paper audit into generated/
generate: venv
	PYTHONHASHSEED=0 $(BIN)/python -m derive generated

## check-generated: regenerate into a temporary folder (removed afterwards); fail on any difference
check-generated: venv
	PYTHONHASHSEED=0 $(BIN)/python -m derive --check generated

## lint: ruff's rules and formatting (configured in pyproject.toml; generated/ excluded)
lint: venv
	$(BIN)/ruff check .
	$(BIN)/ruff format --check .

## test: lint, check-generated, then the whole test suite (tests/test_notebooks.py runs the notebooks)
test: venv lint check-generated
	$(BIN)/python -m pytest -q tests

## test-long: the property tests with a longer hypothesis profile
test-long: venv
	HYPOTHESIS_PROFILE=long $(BIN)/python -m pytest -q tests

## mutation: plausible bugs, each in a copy of the repository, run against their tests (not in test)
mutation: venv
	$(BIN)/python tools/mutation.py

## bench: the benchmark suite; writes benchmarks/RESULTS.md
bench: venv
	$(BIN)/python -m benchmarks.run
	$(BIN)/python -m benchmarks.stiffness
	$(BIN)/python -m benchmarks.motion
	$(BIN)/python -m benchmarks.output
	$(BIN)/python -m benchmarks.sweep
	$(BIN)/python -m benchmarks.family --compile
	$(BIN)/python -m benchmarks.vibration
	$(BIN)/python -m benchmarks.opcost

## reproduce: the paper's Section 4 (Figs. 2-8, CSVs, summary) into $(OUT)/
reproduce: venv-run
	@$(BIN)/pkmflex reproduce --out $(OUT)

## notebooks: render the notebooks (jupytext scripts) to executed .ipynb files in notebooks/
notebooks: venv
	$(BIN)/python tests/test_notebooks.py notebooks

clean:
	rm -rf $(VENV) .pytest_cache .hypothesis generated/__pycache__ $(OUT) site
