# cogtf-bench: `make test` sets everything up and runs the tests; `make benchmark` runs the study.
PYTHON ?= python3
VENV ?= .venv
PROFILE ?= quick
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: help install test test-fast lint format benchmark build-towns build-routes bench clean

help:
	@echo "make test        create $(VENV), install cogtf-bench, run the tests"
	@echo "make test-fast   the tests not marked slow (the inner loop)"
	@echo "make benchmark   run the study end to end (PROFILE=quick|paper, default quick)"
	@echo "make lint        ruff check + format check"
	@echo "make format      ruff format + autofix"
	@echo "make build-towns regenerate envs/<town>/ from the town specs"
	@echo "make build-routes regenerate routes/ from the towns"
	@echo "make bench       speed benchmarks (cogtf-bench bench ...)"

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/pip install --quiet --upgrade pip
	# torch first and exactly pinned: this machine's CPU wheel satisfies it, nothing newer is fetched.
	$(BIN)/pip install --quiet torch==2.13.0
	$(BIN)/pip install --quiet -e ".[dev,cluster,rl]"
	touch $(STAMP)

install: $(STAMP)

test: $(STAMP)
	$(BIN)/ruff check cogtf_bench tests
	$(BIN)/python -m pytest -q

test-fast: $(STAMP)
	$(BIN)/python -m pytest -q -m "not slow"

lint: $(STAMP)
	$(BIN)/ruff check cogtf_bench tests
	$(BIN)/ruff format --check cogtf_bench tests

format: $(STAMP)
	$(BIN)/ruff format cogtf_bench tests
	$(BIN)/ruff check --fix cogtf_bench tests

build-towns: $(STAMP)
	$(BIN)/cogtf-bench build-towns

build-routes: $(STAMP)
	$(BIN)/cogtf-bench build-routes

bench: $(STAMP)
	$(BIN)/cogtf-bench bench env

benchmark: $(STAMP)
	$(BIN)/cogtf-bench benchmark --profile $(PROFILE)

clean:
	rm -rf $(VENV) .pytest_cache .ruff_cache build dist
