# The README's two commands: `make demo` (the main job) and `make test` (the tests).
# Both set up .venv on a fresh machine first.
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: install browser demo test test-quick lint format bench docs results

$(STAMP): pyproject.toml constraints.txt
	$(PYTHON) -m venv $(VENV)
	$(BIN)/pip install --quiet --upgrade pip
	$(BIN)/pip install --quiet -c constraints.txt -e '.[dev,docs,web,ray]'
	touch $(STAMP)

install: $(STAMP)

# Chromium and its driver from Debian, for the browser tests (the site's pages, the web page)
browser:
	@command -v chromium >/dev/null && command -v chromedriver >/dev/null || \
	  { SUDO=$$( [ "$$(id -u)" = 0 ] || echo sudo ); $$SUDO apt-get install -y --no-install-recommends chromium chromium-driver || { $$SUDO apt-get update -qq && $$SUDO apt-get install -y --no-install-recommends chromium chromium-driver; }; }

demo: install
	$(BIN)/taskdecomp demo

# the tests over the cores (pytest-xdist; each worker its own game cache), at most 4 workers
test: install browser
	$(BIN)/pytest -q -n auto --maxprocesses 4

test-quick: install browser
	$(BIN)/pytest -q -n auto --maxprocesses 4 -m "not slow"

docs: install
	DISABLE_MKDOCS_2_WARNING=true NO_MKDOCS_2_WARNING=1 $(BIN)/mkdocs build --strict --quiet

# every published report under docs/results rebuilt from its logs (its tables as committed)
results: install
	$(BIN)/python -m taskdecomp.experiments.republish

lint: install
	$(BIN)/ruff check src tests bench
	$(BIN)/ruff format --check src tests bench
	$(BIN)/mypy

format: install
	$(BIN)/ruff check --fix src tests bench
	$(BIN)/ruff format src tests bench

bench: install
	$(BIN)/python bench/step_rate.py | tee bench/results/step_rate.txt
	$(BIN)/python bench/planner.py | tee bench/results/planner.txt
	$(BIN)/python bench/verify_reward.py | tee bench/results/verify_reward.txt
	$(BIN)/python bench/trainer_fps.py | tee bench/results/trainer_fps.txt
	$(BIN)/python bench/language.py | tee bench/results/language.txt
	$(BIN)/python bench/bad_inputs.py | tee bench/results/bad_inputs.txt
	$(BIN)/python bench/web_latency.py | tee bench/results/web_latency.txt
	$(BIN)/python bench/web_page_latency.py | tee bench/results/web_page_latency.txt
	$(BIN)/python bench/scaling.py | tee bench/results/scaling.txt
	$(BIN)/python bench/greedy_checks.py | tee bench/results/greedy_checks.txt
	$(BIN)/python bench/ordered.py | tee bench/results/ordered.txt
