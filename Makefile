# `make test` and `make demo` each set up .venv with pinned dependencies on a fresh machine.
PY ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: test test-all lint demo demo-docs setup clean studio-build results

setup: $(STAMP)

$(STAMP): pyproject.toml constraints.txt
	test -x $(BIN)/python || $(PY) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -c constraints.txt -e ".[test]"
	touch $(STAMP)

# ruff (pyflakes, import order; settings in pyproject.toml) at the version pinned in constraints.txt, in .venv without
# the rest: a fresh clone lints in seconds. CI (.ci/run) runs it before the tests
RUFF_STAMP := $(VENV)/.ruff-installed
$(RUFF_STAMP): constraints.txt
	test -x $(BIN)/python || $(PY) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet -c constraints.txt ruff
	touch $(RUFF_STAMP)

lint: $(RUFF_STAMP)
	$(BIN)/ruff check .

# the fast tier (CI): every behaviour, the long versions deselected; test-all adds them (tests marked slow). Two
# pytest workers, a test file each at a time (its module fixtures built once): every test runs torch on one thread
# and waits on its training subprocesses, so one worker leaves the second core idle
XDIST := -n 2 --dist loadfile
test: $(STAMP)
	$(BIN)/python -m pytest -m "not slow" $(XDIST)

test-all: $(STAMP)
	$(BIN)/python -m pytest $(XDIST)

# benchmarks/RESULTS.md and the README's results table from benchmarks/results/*.json (tests/test_results_page.py
# checks both are current); plain Python, no torch
results:
	$(PY) tools/results_page.py

demo: $(STAMP)
	$(BIN)/rsmt demo --out demo-output

# the README's demo previews (docs/demo_*.gif): the demo's comparisons at 15 fps in the renderer's palette
demo-docs: demo
	$(BIN)/python -c "from rsmt.commands.demo import compact_gif as c; \
	c('demo-output/styles_side_by_side.gif', 'docs/demo_styles.gif'); \
	c('demo-output/switch_elderly.gif', 'docs/demo_switch.gif'); c('demo-output/moved_target.gif', 'docs/demo_moved.gif')"

# the studio page (src/rsmt/studio/static, committed) from studio/ with the npm versions pinned in its lock file
studio-build:
	cd studio && npm ci --no-audit --no-fund && node build.mjs

clean:
	rm -rf $(VENV) demo-output .pytest_cache
