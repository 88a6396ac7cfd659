# rgtools: `make demo` and `make test` each do all the set-up they need on a fresh Debian machine.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed
SUDO   := $(shell [ "$$(id -u)" = "0" ] || echo sudo)
DEB_PACKAGES := libusb-1.0-0 libgomp1 chromium

.PHONY: setup demo test lint bench clean

$(BIN)/python:
	$(PYTHON) -m venv $(VENV)
	$(BIN)/pip install -q --upgrade pip

# Debian packages: Open3D needs libusb; the browser tests need chromium. Installed only when missing.
.debs:
	@missing=""; for p in $(DEB_PACKAGES); do dpkg -s $$p >/dev/null 2>&1 || missing="$$missing $$p"; done; \
	if [ -n "$$missing" ]; then echo "installing Debian packages:$$missing"; \
	  $(SUDO) apt-get update -qq && DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq --no-install-recommends $$missing; fi
	@touch .debs

# torch is pinned first: an unpinned torch would pull a multi-GB CUDA build.
$(STAMP): $(BIN)/python pyproject.toml .debs
	$(BIN)/pip install -q torch==2.13.0
	$(BIN)/pip install -q -e '.[annotator,train,vlm,llm,ray,dev]' torch==2.13.0
	@touch $(STAMP)

setup: $(STAMP)

demo: setup
	$(BIN)/rgtools demo

test: setup
	$(BIN)/ruff check .
	$(BIN)/python -m pytest

bench: setup
	for f in benchmarks/bench_*.py; do $(BIN)/python $$f || exit 1; done

clean:
	rm -rf $(VENV) .debs .pytest_cache .ruff_cache
