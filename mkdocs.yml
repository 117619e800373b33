site_name: taskdecomp
site_description: User-defined tasks for a home robot -> sub-tasks (TextWorld) and dense rewards (MiniGrid)
docs_dir: docs
site_dir: out/site
strict: true
theme:
  name: material
  # the system's fonts: no request to Google Fonts (the site reads offline, no console error)
  font: false
  features: [navigation.sections, content.code.copy]
markdown_extensions:
  - tables
  - admonition
  - pymdownx.superfences
  - pymdownx.snippets:
      base_path: ["."]
      check_paths: true
plugins:
  - search
  - gen-files:
      scripts: [docs/gen_pages.py]
exclude_docs: |
  gen_pages.py
  web_screenshot.py
  results/**/logs/
validation:
  nav:
    omitted_files: info
    not_found: warn
  links:
    not_found: warn
    anchors: warn
    absolute_links: warn
    unrecognized_links: warn
nav:
  - Home: index.md
  - Getting started: getting-started.md
  - Writing a scene: scenes.md
  - Commands and tasks: commands.md
  - The planner: planner.md
  - Rewards and the shield: rewards.md
  - Verify: verify.md
  - "Tasks with time": tasks-with-time.md
  - Training: training.md
  - Carrying out a command: run.md
  - Experiments and reports: experiments.md
  - The web page: web.md
  - Architecture: architecture.md
  - Extending: extending.md
  - Reference:
      - Scene format: reference/scene-format.md
      - Training options: reference/training-options.md
  - Results:
      - results/index.md
      - "2026-12-14: the paper's protocol": results/2026-12-14-protocol.md
      - "2026-12-14: the shield, measured apart": results/2026-12-14-shield.md
      - "2026-12-14: ours": results/2026-12-14-ours.md
      - "2026-12-14: trained past the solve point": results/2026-12-14-long.md
      - "2026-12-14: scaling with the house": results/2026-12-14-scaling.md
      - "2026-12-15: the default trainer": results/2026-12-15-trainer.md
      - "2026-12-15: tasks with time": results/2026-12-15-temporal.md
      - "2026-12-15: generated houses, a pilot": results/2026-12-15-houses.md
      - "2026-12-15: learning at the scale of a home": results/2026-12-15-houses-study.md
      - "2026-12-15: the kind and the route": results/2026-12-15-home-preset.md
      - "2026-12-15: routing the drops, and stability": results/2026-12-15-drops-and-stability.md
      - "2026-12-15: the solved guard": results/2026-12-15-guard.md
      - "2026-12-15: the guard clears the memory, the best check kept": results/2026-12-15-forget.md
      - "2026-12-22: one policy for any command": results/2026-12-22-any-command.md
  - Benchmarks: benchmarks.md
