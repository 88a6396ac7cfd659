# rgtools: `make demo` and `make test` each do all the set-up they need on a fresh Debian machine.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed
SUDO   := $(shell [ "$$(id -u)" = "0" ] || echo sudo)
DEB_PACKAGES := libusb-1.0-0 libgomp1 chromium

.PHONY: setup demo demo-full test lint bench clean gnapi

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

# graspnetAPI 1.2.11 in its own venv, for tests/test_graspnetapi.py (skipped without it). Its metadata pins
# numpy==1.20.3 and transforms3d==0.3.1, which do not work on Python 3.11 / NumPy 2: install it without
# dependencies, then the ones it imports (docs/graspnet.md).
GNAPI := .gnapi-venv
$(GNAPI)/.installed: .debs
	$(PYTHON) -m venv $(GNAPI)
	$(GNAPI)/bin/pip install -q --no-deps graspnetapi==1.2.11
	$(GNAPI)/bin/pip install -q numpy scipy transforms3d==0.4.2 open3d-cpu trimesh cvxopt autolab_core \
	  scikit-image Pillow tqdm grasp_nms
	@touch $@

gnapi: $(GNAPI)/.installed

demo: setup
	$(BIN)/rgtools demo

# every row of the paper's Table III (3 models × RGB / RGB-D) and the no-language ablation
demo-full: setup
	$(BIN)/rgtools demo --full

# graspnetAPI's own evaluator runs in the tests when its venv builds (a failed install only skips that test)
test: setup
	-$(MAKE) --no-print-directory gnapi
	$(BIN)/ruff check .
	$(BIN)/python -m pytest

bench: setup
	for f in benchmarks/bench_*.py; do $(BIN)/python $$f || exit 1; done

clean:
	rm -rf $(VENV) $(GNAPI) .debs .pytest_cache .ruff_cache
