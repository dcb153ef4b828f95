# `make test` and `make demo` each set up .venv with pinned dependencies on a fresh machine.
PY ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: test test-all test-blender blender-addon lint demo demo-docs setup clean studio-build results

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
	$(MAKE) test-blender

# the Blender add-on (docs/blender.md): dist/rsmt_blender.zip, to install in Blender (Preferences > Add-ons)
blender-addon:
	mkdir -p dist
	$(PY) -c "import pathlib, zipfile; z = zipfile.ZipFile('dist/rsmt_blender.zip', 'w', zipfile.ZIP_DEFLATED); \
	[z.write(p, p.relative_to('blender')) for p in sorted(pathlib.Path('blender/rsmt_blender').rglob('*.py'))]; z.close()"

# the Blender tier (tests/blender; not in `make test`): its own venv with bpy from PyPI (Python 3.11, pins in
# blender/requirements.txt) and rsmt without its dependencies (no torch), on an export made with .venv's rsmt.
# RSMT_BLENDER_SHOTS=docs also renders docs/blender_transition.png
BLENDER_PY ?= python3.11
BLENDER_VENV := .venv-blender
BLENDER_STAMP := $(BLENDER_VENV)/.installed
BLENDER_EXPORT := build/blender-export/rsmt.onnx
BLENDER_CHARACTER := build/blender-character/rsmt.onnx
$(BLENDER_STAMP): pyproject.toml blender/requirements.txt
	test -x $(BLENDER_VENV)/bin/python || $(BLENDER_PY) -m venv $(BLENDER_VENV)
	$(BLENDER_VENV)/bin/python -m pip install --quiet -r blender/requirements.txt
	$(BLENDER_VENV)/bin/python -m pip install --quiet --no-deps -e .
	touch $@

$(BLENDER_EXPORT): $(STAMP)
	mkdir -p $(dir $@)
	$(BIN)/rsmt export-onnx --out $@

$(BLENDER_CHARACTER): $(STAMP)
	mkdir -p $(dir $@)
	$(BIN)/rsmt export-onnx --character tests/data/mixamo/idle.bvh --out $@

test-blender: $(BLENDER_STAMP) $(BLENDER_EXPORT) $(BLENDER_CHARACTER) blender-addon
	RSMT_EXPORT=$(BLENDER_EXPORT) RSMT_CHARACTER_EXPORT=$(BLENDER_CHARACTER) $(BLENDER_VENV)/bin/python -m pytest --confcutdir=tests/blender -p no:cacheprovider \
	tests/blender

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
	rm -rf $(VENV) $(BLENDER_VENV) demo-output .pytest_cache dist
