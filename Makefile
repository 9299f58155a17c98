# Two entry points for a new machine: `make demo` and `make test`.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed

.PHONY: demo test test-quick install artifacts clean

$(BIN)/python:
	$(PYTHON) -m venv $(VENV)

$(STAMP): $(BIN)/python pyproject.toml
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e '.[test]'
	touch $(STAMP)

install: $(STAMP)

demo: $(STAMP)
	$(BIN)/prover certify four-point --smoothness 0 --steps 2 --out certificates/demo
	$(BIN)/prover check certificates/demo/four-point-C0-L2.json

# In parallel (pytest-xdist, one worker per core; a test file stays on one worker, so its
# module fixtures are built once).  test-quick leaves out the tests marked slow.
PYTEST := $(BIN)/python -m pytest -n auto --dist loadfile

test: $(STAMP)
	$(PYTEST)

test-quick: $(STAMP)
	$(PYTEST) -m "not slow"

# Regenerate every committed artifact (certificates/, reports/); CI checks they are current.
artifacts: $(STAMP)
	$(BIN)/prover certify four-point --smoothness 0 --steps 2 --out certificates/demo > /dev/null
	$(BIN)/prover reproduce dgl88 --out .
	$(BIN)/prover reproduce k98 --out .
	$(BIN)/prover reproduce hids02 --out .
	$(BIN)/prover reproduce beyond --out .   # several minutes: products and polytopes

clean:
	rm -rf $(VENV) build *.egg-info
