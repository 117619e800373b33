// The command: its reading as you type, near misses to click, the plan drawn on the map
// step by step, and verify's verdicts as they come (server-sent events).
"use strict";
let planEvents = null;

const readCommand = latest(async () => {
  const command = $("command").value.trim();
  if (!command || !state.valid) {
    $("understood").textContent = ""; $("suggestions").replaceChildren();
    if (!command) showError("command-error", null);
    return;
  }
  const version = state.version;
  const answer = await postJSON(api("read"), { model: state.model, command });
  if (command !== $("command").value.trim() || version !== state.version) return;
  showReading(answer);
});

// the plan shown is of another command or home: its steps, verdicts and labels go
function clearPlan(note = "") {
  if (planEvents) { planEvents.close(); planEvents = null; }
  state.plan = null; state.step = null;
  $("subtasks").replaceChildren(); $("commands").replaceChildren(); $("verdicts").replaceChildren();
  $("step-label").textContent = "";
  $("plan-status").textContent = note;
  drawMap();
}

function showReading(answer) {
  $("understood").textContent = answer.ok ? `understood: ${answer.understood}` : "";
  showError("command-error", answer.ok ? null : answer.message);
  const buttons = Object.entries(answer.ok ? {} : answer.suggestions || {}).map(([written, meant]) =>
    el("button", { class: "suggestion", text: `${meant} (for '${written}')`, on: { click: () => {
      $("command").value = $("command").value.replace(new RegExp(`\\b${written}\\b`, "i"), meant);
      readCommand();
    } } }));
  $("suggestions").replaceChildren(...buttons);
}

async function plan() {
  const command = $("command").value.trim();
  if (!command) return;
  clearPlan();
  const answer = await postJSON(api("plan"), { model: state.model, command });
  showReading(answer);
  if (!answer.ok) return;
  $("plan-status").textContent = "planning...";
  const source = new EventSource(api(`plan/${answer.ticket}`));
  planEvents = source;
  source.addEventListener("plan", (e) => { showPlan(JSON.parse(e.data)); $("plan-status").textContent = "verifying..."; });
  source.addEventListener("note", (e) => $("verdicts").append(el("li", { class: "muted", text: JSON.parse(e.data).message })));
  source.addEventListener("check", (e) => {
    const c = JSON.parse(e.data);
    $("verdicts").append(el("li", { class: c.passed ? "pass" : "fail", text: `${c.passed ? "PASS" : "FAIL"} ${c.name}: ${c.detail}` }));
  });
  source.addEventListener("done", (e) => {
    const passed = JSON.parse(e.data).passed;
    $("plan-status").textContent = passed === null ? "" : passed ? "verified" : "verify found a problem";
  });
  source.addEventListener("error", (e) => {
    if (e.data) { showError("command-error", JSON.parse(e.data).message); $("plan-status").textContent = ""; }
    source.close();
  });
  source.addEventListener("end", () => source.close());
}

function showPlan(data) {
  state.plan = data;
  state.step = data.subtasks.length;
  $("subtasks").replaceChildren(...data.subtasks.map((s, i) =>
    el("li", { "data-step": i + 1, text: `${s.text}  [${s.rule}]` })));
  $("commands").replaceChildren(...data.commands.map((c) => el("li", { text: c })));
  showStep();
}

function showStep() {
  if (!state.plan) return;
  const n = state.plan.subtasks.length;
  document.querySelectorAll("#subtasks li").forEach((li) =>
    li.classList.toggle("current", Number(li.dataset.step) === state.step && state.step < n + 1));
  $("step-label").textContent = state.step >= n ? `the whole plan: ${n} sub-tasks` : `sub-task ${state.step} of ${n}`;
  drawMap();
}

function drawPlan(ctx) {
  const data = state.plan;
  if (!data || !state.valid) return;
  const centre = ([x, y]) => [x * T + T / 2, y * T + T / 2];
  const colors = ["#ff0", "#0ff", "#f8f", "#8f8", "#fa5", "#aaf"];
  let at = state.valid.agent;
  ctx.lineWidth = 3;
  for (const step of data.steps) {
    if (step.subtask > state.step) break;
    ctx.strokeStyle = colors[(step.subtask - 1) % colors.length];
    ctx.beginPath(); ctx.moveTo(...centre(at));
    for (const cell of step.cells) { ctx.lineTo(...centre(cell)); at = cell; }
    ctx.stroke();
  }
  data.subtasks.forEach((s, i) => {
    if (i + 1 > state.step || !s.cells.length) return;
    const [cx, cy] = centre(s.cells[0]);
    const dx = (i % 3) * 9 - 9;
    ctx.fillStyle = colors[i % colors.length]; ctx.beginPath(); ctx.arc(cx + dx, cy - 6, 8, 0, 7); ctx.fill();
    ctx.fillStyle = "#000"; ctx.font = "bold 11px sans-serif"; ctx.textAlign = "center";
    ctx.fillText(String(i + 1), cx + dx, cy - 2);
  });
}

function setupCommand() {
  $("command").value = sessionStorage.getItem("taskdecomp-command") || "";
  $("command").addEventListener("input", () => {
    sessionStorage.setItem("taskdecomp-command", $("command").value); // kept over a reload
    if (state.plan || planEvents) clearPlan("the command changed: plan again");
    readCommand();
  });
  $("command").addEventListener("keydown", (e) => { if (e.key === "Enter") plan(); });
  $("plan-button").addEventListener("click", plan);
  $("step-prev").addEventListener("click", () => { if (state.plan) { state.step = Math.max(1, Math.min(state.step, state.plan.subtasks.length) - 1); showStep(); } });
  $("step-next").addEventListener("click", () => { if (state.plan) { state.step = Math.min(state.plan.subtasks.length, state.step + 1); showStep(); } });
  $("step-all").addEventListener("click", () => { if (state.plan) { state.step = state.plan.subtasks.length; showStep(); } });
}
