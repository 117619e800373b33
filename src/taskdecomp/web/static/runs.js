// Training: runs started with a preset, their progress and success curve live (server-sent
// events), stop and resume, a report in the page; watching an episode of a run's policy.
"use strict";
const opened = new Set(); // episodes and reports this page opened already
let queuedJob = null; // the run the "queued" note is about, until it leaves the queue

function curve(points, total) {
  const canvas = el("canvas", { width: 260, height: 80, class: "curve" });
  const ctx = canvas.getContext("2d");
  const right = Math.max(total || 0, ...points.map((p) => p[0]), 1);
  ctx.strokeStyle = "#ddd"; ctx.strokeRect(0, 0, 260, 80);
  ctx.fillStyle = "#888"; ctx.font = "9px sans-serif"; ctx.fillText("success", 3, 10);
  ctx.strokeStyle = "#2a6"; ctx.lineWidth = 2; ctx.beginPath();
  let first = true;
  points.forEach(([frames, success]) => {
    if (success === null) return; // no episode ended in that update
    const x = (frames / right) * 256 + 2, y = 78 - success * 74;
    if (first) ctx.moveTo(x, y); else ctx.lineTo(x, y);
    first = false;
  });
  ctx.stroke();
  return canvas;
}

function act(job, action) {
  return async () => {
    const answer = await postJSON(api(`jobs/${job.id}/${action}`), {});
    $("train-status").textContent = answer.ok ? "" : answer.message || answer.detail;
  };
}

function drawJobs(jobs) {
  const items = jobs.filter((j) => j.kind === "train").map((job) => {
    const p = job.progress;
    const share = p.total ? ` ${p.frames.toLocaleString()} of ${p.total.toLocaleString()} frames` : "";
    const known = p.points.filter((q) => q[1] !== null);
    const last = known.length ? `, success ${known[known.length - 1][1].toFixed(2)}` : "";
    const buttons = [];
    if (job.state === "running" || job.state === "queued") buttons.push(el("button", { class: "stop", text: "stop", on: { click: act(job, "stop") } }));
    if (["stopped", "interrupted", "failed"].includes(job.state) && !p.finished) buttons.push(el("button", { class: "resume", text: "resume", on: { click: act(job, "resume") } }));
    if (p.finished) {
      buttons.push(el("button", { class: "report", text: "report", on: { click: act(job, "report") } }));
      buttons.push(el("button", { class: "episode", text: "watch an episode", on: { click: act(job, "episode") } }));
    }
    return el("div", { class: "job", "data-job": job.id, "data-state": job.state },
      el("div", { class: "row" }, el("b", { text: job.state }), el("span", { text: `${job.label}:${share}${last}` }), ...buttons),
      ...(job.error ? [el("div", { class: "error", text: job.error })] : []),
      curve(p.points, p.total));
  });
  const others = jobs.filter((j) => j.kind !== "train").map((job) =>
    el("div", { class: "job small", "data-job": job.id, "data-state": job.state, text: `${job.state}: ${job.label}${job.error ? " - " + job.error : ""}` }));
  $("jobs").replaceChildren(...items, ...others);
  const queued = queuedJob && jobs.find((j) => j.id === queuedJob);
  if (queued && queued.state !== "queued") { queuedJob = null; $("train-status").textContent = ""; }
  for (const job of jobs) {
    if (job.state !== "finished" || opened.has(job.id)) continue;
    if (job.kind === "episode" && job.created * 1000 > state.loaded - 5000) { opened.add(job.id); loadEpisode(job.id); }
    if (job.kind === "report" && job.created * 1000 > state.loaded - 5000) { opened.add(job.id); loadReport(job.id); }
  }
}

// `code` and **bold** of a line of the report, as nodes (text only: nothing read as HTML)
function inline(text) {
  return text.split(/(`[^`]+`|\*\*[^*]+\*\*)/).filter(Boolean).map((part) =>
    part.startsWith("`") && part.length > 2 ? el("code", { text: part.slice(1, -1) })
      : part.startsWith("**") && part.length > 4 ? el("b", { text: part.slice(2, -2) })
        : document.createTextNode(part));
}

function reportTable(lines) {
  const cells = (line) => line.replace(/^\|/, "").replace(/\|\s*$/, "").split("|").map((c) => c.trim());
  const rows = lines.filter((line) => !/^\|[\s:|-]+\|?\s*$/.test(line)).map(cells); // no |---| rule
  const [head, ...body] = rows;
  return el("table", { class: "report-table" },
    el("thead", {}, el("tr", {}, ...head.map((c) => el("th", {}, ...inline(c))))),
    el("tbody", {}, ...body.map((r) => el("tr", {}, ...r.map((c) => el("td", {}, ...inline(c)))))));
}

// the report's markdown as the page shows it: headings, its figures, tables and paragraphs
function reportNodes(id, markdown, files) {
  const nodes = [], table = [];
  const flush = () => { if (table.length) nodes.push(reportTable(table.splice(0))); };
  for (const line of markdown.split("\n")) {
    const heading = line.match(/^(#+) (.*)/), image = line.match(/^!\[(.*)\]\((.*)\)$/);
    if (line.startsWith("|")) { table.push(line); continue; }
    flush();
    if (heading) nodes.push(el(`h${Math.min(heading[1].length + 2, 6)}`, { text: heading[2] }));
    else if (image && files.includes(image[2])) nodes.push(el("img", { src: api(`reports/${id}/${image[2]}`), alt: image[1] }));
    else if (line.trim()) nodes.push(el("p", { class: "small" }, ...inline(line.replace(/^[-*] /, "• "))));
  }
  flush();
  return nodes;
}

async function loadReport(id) {
  const answer = await getJSON(api(`reports/${id}`));
  const box = $("report");
  box.hidden = false;
  box.replaceChildren(el("h3", { text: "report" }), ...reportNodes(id, answer.markdown, answer.files));
  box.scrollIntoView();
}

async function loadEpisode(id) {
  state.episode = await getJSON(api(`episodes/${id}`));
  state.frame = 0;
  $("ep-slider").max = state.episode.frames.length - 1;
  showFrame();
  $("watch").scrollIntoView();
}

function showFrame() {
  const ep = state.episode;
  if (!ep) return;
  const f = ep.frames[state.frame];
  $("ep-frame").src = f.image;
  $("ep-frame").hidden = false; // hidden until there is a frame (no broken image)
  $("ep-slider").value = state.frame;
  $("ep-status").textContent = `${ep.run}: step ${state.frame} of ${ep.steps}${ep.success ? " (success)" : ""}`;
  const rows = [["sub-task", `${f.subtask + 1 > ep.subtasks.length ? "-" : f.subtask + 1}. ${f.subtask_text}`],
    ["action", f.action || "(start)"], ["reward", f.reward], ["return", f.return]];
  $("ep-info").replaceChildren(...rows.flatMap(([k, v]) => [el("dt", { text: k }), el("dd", { text: String(v) })]));
}

let playing = null;
function play() {
  if (playing) { clearInterval(playing); playing = null; $("ep-play").textContent = "play"; return; }
  if (!state.episode) return;
  $("ep-play").textContent = "pause";
  playing = setInterval(() => {
    if (state.frame >= state.episode.frames.length - 1) { play(); return; }
    state.frame += 1; showFrame();
  }, 150);
}

async function setupRuns() {
  state.loaded = Date.now();
  const presets = await getJSON("/api/presets");
  options($("preset"), Object.keys(presets.presets), presets.default);
  const describe = () => { $("preset-text").textContent = presets.presets[$("preset").value]; };
  $("preset").addEventListener("change", describe); describe();
  $("train-button").addEventListener("click", async () => {
    const answer = await postJSON(api("train"), {
      model: state.model, preset: $("preset").value, frames: Number($("frames").value),
      eval_episodes: Number($("eval-episodes").value),
      command: $("command").value.trim() || null,
    });
    $("train-status").textContent = answer.ok ? "queued" : answer.message;
    queuedJob = answer.ok ? answer.job.id : null;
  });
  $("ep-play").addEventListener("click", play);
  $("ep-prev").addEventListener("click", () => { if (state.episode && state.frame > 0) { state.frame -= 1; showFrame(); } });
  $("ep-next").addEventListener("click", () => { if (state.episode && state.frame < state.episode.frames.length - 1) { state.frame += 1; showFrame(); } });
  $("ep-slider").addEventListener("input", (e) => { if (state.episode) { state.frame = Number(e.target.value); showFrame(); } });
  const events = new EventSource(api("jobs/events"));
  events.addEventListener("jobs", (e) => drawJobs(JSON.parse(e.data).jobs));
}
