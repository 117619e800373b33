# Bad output paths, runs folders and faults (issue 31, first half): each must end in one line
# naming the fault, this exit status, nothing written and nothing of {tmp} changed or lost.
# Besides the fixtures of bad_commands.yaml, {tmp} holds runs/ (one run), project/runs/ (one
# run) with project/notes.txt, docs/thesis.txt, pddl/domain.pddl, a FIFO `fifo`, a dangling
# link `dangling`, scene.yaml (medium), damaged/ (runs whose summary.json is cut, log.csv
# has words for numbers). Made by bad_input_cases.make_output_fixtures.
- {args: [report, "{tmp}/runs", --out, "{tmp}/runs"], exit: 2, says: "--out {tmp}/runs is RUNS_DIR"}
- {args: [report, "{tmp}/project/runs", --out, "{tmp}/project"], exit: 2, says: "--out {tmp}/project holds RUNS_DIR"}
- {args: [report, "{tmp}/project/runs", --out, "{tmp}/project", --force], exit: 2, says: "which this command reads"}
- {args: [report, "{tmp}/runs", --out, "{tmp}/docs"], exit: 2, says: "holds files that are not a report's (thesis.txt); choose a new or empty folder, or pass --force"}
- {args: [report, "{tmp}/runs", --out, "{tmp}/runs/run1"], exit: 2, says: "holds files that are not a report's (config.json, log.csv)"}
- {args: [report, "{tmp}/runs", --out, "{tmp}/file.txt"], exit: 2, says: "is a file, not a folder"}
- {args: [report, "{tmp}/runs", --out, "{tmp}/fifo"], exit: 2, says: "is a device or another special file"}
- {args: [report, "{tmp}/runs", --out, "{tmp}/dangling"], exit: 2, says: "is a link to nowhere, which does not exist"}
- {args: [report, "{tmp}/runs", --out, "{tmp}/dangling/report"], exit: 2, says: "is a link to nowhere, which does not exist"}
- {args: [report, "{tmp}/damaged", --out, "{tmp}/report"], exit: 2, says: "no runs (folders with config.json and log.csv) to report on (2 left out: damaged; {tmp}/damaged/cut/summary.json: not a readable summary JSON"}
- {args: [report, "{tmp}/runs", --out, ""], exit: 2, says: "argument --out: is empty"}
- {args: [plan, medium, --pddl, "{tmp}/pddl"], exit: 2, says: "pddl/domain.pddl exists; choose another path or pass --force"}
- {args: [plan, medium, --pddl, "{tmp}/fifo"], exit: 2, says: "is a device or another special file"}
- {args: [plan, medium, --pddl, "{tmp}/file.txt"], exit: 2, says: "is a file, not a folder"}
- {args: [plan, medium, --pddl, "{tmp}/new", --json, "{tmp}/new/domain.pddl"], exit: 2, says: "name the same path"}
- {args: [plan, medium, --json, "{tmp}/same.out", --reward-machine, "{tmp}/same.out"], exit: 2, says: "--reward-machine {tmp}/same.out and --json name the same path"}
- {args: [plan, medium, --json, "{tmp}/same.out", --reward-machine, "{tmp}/./same.out"], exit: 2, says: "name the same path"}
- {args: [plan, medium, --planner, q-learning, --json, "{tmp}/x.png", --plot, "{tmp}/x.png"], exit: 2, says: "--plot {tmp}/x.png and --json name the same path"}
- {args: [plan, "{tmp}/scene.yaml", --json, "{tmp}/scene.yaml", --force], exit: 2, says: "--json {tmp}/scene.yaml is SCENE"}
- {args: [plan, medium, --json, "{tmp}/fifo", --force], exit: 2, says: "never replaced, with --force neither"}
- {args: [plan, medium, --json, "{tmp}/dangling"], exit: 2, says: "is a link to nowhere, which does not exist"}
- {args: [plan, medium, --reward-machine, "{tmp}/existing.png"], exit: 2, says: "exists; choose another path or pass --force"}
- {args: [generate, --out, "{tmp}/fifo", --force], exit: 2, says: "--out {tmp}/fifo is a device or another special file"}
- {args: [generate, --out, "{tmp}/file.txt"], exit: 2, says: "--out {tmp}/file.txt exists"}
- {args: [generate, --out, "{tmp}/docs"], exit: 2, says: "is a folder; give the path of a file"}
- {args: [show, medium, --out, "{tmp}/fifo", --force], exit: 2, says: "is a device or another special file"}
- {args: [show, "{tmp}/scene.yaml", --out, "{tmp}/scene.yaml", --force], exit: 2, says: "is SCENE_OR_PATH"}
- {args: [task, medium, --json, "{tmp}/fifo", --force], exit: 2, says: "is a device or another special file"}
- {args: [verify, medium, --json, "{tmp}/fifo", --force], exit: 2, says: "is a device or another special file"}
- {args: [train, --runs-dir, "{tmp}/dangling"], exit: 2, says: "--runs-dir {tmp}/dangling is a link to nowhere"}
- {args: [train, --runs-dir, "{tmp}/fifo"], exit: 2, says: "is a device or another special file"}
- {args: [experiment, --runs-dir, "{tmp}/runs", --report, "{tmp}/runs", --frames, "2048"], exit: 2, says: "--report {tmp}/runs is RUNS_DIR"}
- {args: [experiment, --runs-dir, "{tmp}/project/runs", --report, "{tmp}/project", --frames, "2048"], exit: 2, says: "holds RUNS_DIR"}
- {args: [experiment, --runs-dir, "{tmp}/exp", --report, "{tmp}/docs", --frames, "2048"], exit: 2, says: "holds files that are not a report's (thesis.txt)"}
- {args: [experiment, --runs-dir, "{tmp}/dangling", --frames, "2048"], exit: 2, says: "is a link to nowhere"}
- {args: [experiment, --backend, ray, --address, "256.1.1.1:1", --runs-dir, "{tmp}/exp", --frames, "2048"], exit: 2, says: "--address 256.1.1.1:1: no Ray cluster answers there"}
- {args: [experiment, --backend, ray, --address, "nohost", --runs-dir, "{tmp}/exp", --frames, "2048"], exit: 2, says: "write HOST:PORT of a Ray cluster's head node"}
- {args: [demo, --runs-dir, "{tmp}/runs", --report, "{tmp}/runs"], exit: 2, says: "--report {tmp}/runs is RUNS_DIR"}
- {args: [demo, --runs-dir, "{tmp}/exp", --report, "{tmp}/docs"], exit: 2, says: "holds files that are not a report's (thesis.txt)"}
- {args: [verify, medium, --plan, "{bad}/plans/damaged_subtasks_null.json"], exit: 2, says: "field 'subtasks' must be a list of sub-tasks (a sub-task is {verb, object[, target, key]}), got null"}
