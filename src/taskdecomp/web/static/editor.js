// The map: drawn as `taskdecomp show` draws it (the server's render) with the names over
// it, painted with the tools; every change checked by the loader after a pause in typing.
"use strict";
const TILE = { "#": "#777", ".": "#111", "@": "#111" };
const COLOR = { red: "#e33", green: "#3b3", blue: "#36e", purple: "#a4e", yellow: "#ec3", grey: "#999" };
const NEW = {
  door: { name: "door", kind: "door", state: "closed", color: "yellow" },
  support: { name: "table", kind: "support", color: "purple" },
  container: { name: "box", kind: "container", state: "closed", color: "blue" },
  movable: { name: "ball", kind: "movable", color: "red" },
  key: { name: "key", kind: "key", color: "yellow" },
};

function cellOf(event) {
  const box = $("map").getBoundingClientRect();
  return [Math.floor((event.clientX - box.left) / T), Math.floor((event.clientY - box.top) / T)];
}

function setCell(x, y, ch) {
  const rows = state.model.rows;
  if (y <= 0 || y >= rows.length - 1 || x <= 0 || x >= rows[y].length - 1) {
    if (ch !== "#") return false; // the border stays wall
  }
  if (rows[y][x] === ch) return false;
  rows[y] = rows[y].slice(0, x) + ch + rows[y].slice(x + 1);
  return true;
}

function dropUnusedLetters() {
  const onMap = new Set(state.model.rows.join(""));
  for (const [key, obj] of Object.entries(state.model.objects)) {
    if (key.length === 1 && !onMap.has(key) && !obj.in && !obj.on) delete state.model.objects[key];
  }
}

let dragLetter = null;
function paint(x, y, first) {
  const m = state.model;
  if (y < 0 || y >= m.rows.length || x < 0 || x >= m.rows[0].length) return;
  const tool = state.tool;
  if (tool === "wall" || tool === "floor") {
    if (!setCell(x, y, tool === "wall" ? "#" : ".")) return;
  } else if (tool === "agent") {
    if (!first) return;
    m.rows = m.rows.map((row) => row.replace(/@/g, "."));
    setCell(x, y, "@");
  } else if (tool === "room") {
    if (!first) return;
    m.rooms[uniqueName("room")] = [x, y];
  } else {
    const spread = (tool === "support" || tool === "container") && !first && dragLetter;
    if (!first && !spread) return;
    let letter = spread ? dragLetter : freeLetter();
    if (!letter) return;
    if (!spread) {
      m.objects[letter] = { ...NEW[tool], name: uniqueName(NEW[tool].name) };
      dragLetter = letter;
    }
    if (!setCell(x, y, letter)) return;
  }
  dropUnusedLetters();
  changed();
}

function drawMap() {
  const m = state.model;
  if (!m) return;
  const canvas = $("map");
  const width = m.rows.reduce((w, r) => Math.max(w, r.length), 0);
  if (canvas.width !== width * T || canvas.height !== m.rows.length * T) {
    canvas.width = width * T; canvas.height = m.rows.length * T;
  }
  const ctx = canvas.getContext("2d");
  ctx.clearRect(0, 0, canvas.width, canvas.height);
  const rendered = state.render && state.render.version === state.version;
  if (rendered) ctx.drawImage(state.render.image, 0, 0);
  else drawTiles(ctx, m);
  drawNames(ctx, m);
  if (state.error && state.error.cell) {
    const [x, y] = state.error.cell;
    ctx.strokeStyle = "#f33"; ctx.lineWidth = 3; ctx.strokeRect(x * T + 2, y * T + 2, T - 4, T - 4);
  }
  if (typeof drawPlan === "function") drawPlan(ctx);
}

function drawTiles(ctx, m) {
  m.rows.forEach((row, y) => [...row].forEach((ch, x) => {
    const obj = m.objects[ch];
    ctx.fillStyle = TILE[ch] || (obj && COLOR[obj.color]) || "#c0c";
    ctx.fillRect(x * T, y * T, T, T);
    if (ch === "@") {
      ctx.fillStyle = "#e33"; ctx.beginPath();
      ctx.moveTo(x * T + 6, y * T + 6); ctx.lineTo(x * T + T - 6, y * T + T / 2);
      ctx.lineTo(x * T + 6, y * T + T - 6); ctx.fill();
    }
    ctx.strokeStyle = "#333"; ctx.strokeRect(x * T, y * T, T, T);
  }));
}

function drawNames(ctx, m) {
  ctx.font = "10px sans-serif"; ctx.textAlign = "center";
  const seen = new Set();
  m.rows.forEach((row, y) => [...row].forEach((ch, x) => {
    const obj = m.objects[ch];
    if (!obj || seen.has(ch)) return;
    seen.add(ch);
    label(ctx, obj.name || ch, x * T + T / 2, y * T + T - 3);
  }));
  ctx.font = "italic 11px sans-serif";
  for (const [name, cell] of Object.entries(m.rooms)) {
    if (Array.isArray(cell)) label(ctx, name, cell[0] * T + T / 2, cell[1] * T + 12, "#ffd");
  }
}

function label(ctx, text, x, y, color = "#fff") {
  ctx.lineWidth = 3; ctx.strokeStyle = "#000"; ctx.strokeText(text, x, y);
  ctx.fillStyle = color; ctx.fillText(text, x, y);
}

const validate = latest(async () => {
  const version = state.version;
  const answer = await postJSON(api("validate"), state.model);
  if (version !== state.version) return; // an older edit's answer
  state.text = answer.text || "";
  state.valid = answer.ok ? answer.scene : null;
  showFieldError(answer.ok ? null : answer.error);
  $("scene-status").textContent = answer.ok
    ? `the loader accepts it: ${answer.scene.label}, ${answer.scene.rooms.length} room(s)` : "";
  showYaml(answer.error);
  if (answer.ok) await render(version);
  drawMap();
  if (typeof readCommand === "function") readCommand(); // read again in the changed home
});

async function render(version) {
  const response = await fetch(api(`render?tile=${T}`), {
    method: "POST", headers: { "Content-Type": "application/json" }, body: JSON.stringify(state.model),
  });
  const png = (response.headers.get("content-type") || "").startsWith("image/png");
  if (!response.ok || !png || version !== state.version) return; // drawn as tiles instead
  const image = new Image();
  image.src = URL.createObjectURL(await response.blob());
  await image.decode();
  if (state.render) URL.revokeObjectURL(state.render.image.src);
  state.render = { image, version };
}

function showYaml(error) {
  const pre = $("yaml");
  pre.replaceChildren(...state.text.split("\n").map((line, i) =>
    el("div", { class: error && error.line === i + 1 ? "bad" : "", text: line || " " })));
}

function showFieldError(error) {
  state.error = error;
  document.querySelectorAll(".invalid").forEach((n) => n.classList.remove("invalid"));
  document.querySelectorAll(".field-error").forEach((n) => n.remove());
  showError("scene-error", error ? error.message : null);
  if (!error) return;
  const where = error.message.match(/map row (\d+), column (\d+)/);
  if (where) error.cell = [Number(where[2]), Number(where[1])];
  let field = error.field || "";
  while (field) { // the field named, else the nearest one above it
    const node = document.querySelector(`[data-field="${CSS.escape(field)}"]`);
    if (node) {
      node.classList.add("invalid");
      node.after(el("span", { class: "field-error", text: `${error.problem}${error.fix ? ". " + error.fix : ""}` }));
      return;
    }
    field = field.includes(".") ? field.slice(0, field.lastIndexOf(".")) : "";
  }
}

function changed(redrawPanel = true, edited = true) {
  state.version += 1;
  if (edited) { // an edit: the save note and the command's reading are out of date
    state.dirty = true;
    if ($("save-status").textContent) $("save-status").textContent = "unsaved changes";
  }
  if (typeof clearPlan === "function" && state.plan) clearPlan("the home changed: plan again");
  sessionStorage.setItem("taskdecomp-model", JSON.stringify(state.model)); // kept over a reload
  if (redrawPanel && typeof drawPanel === "function") drawPanel();
  drawMap();
  validate();
}

function setModel(model) {
  state.model = model;
  state.render = null;
  $("save-name").value = model.name || "my-home";
  state.dirty = false;
  $("save-status").textContent = "";
  showError("upload-error", null); // the scene before's messages go with it
  changed(true, false);
}

function newModel(width, height) {
  const rows = [];
  for (let y = 0; y < height; y++) {
    const inner = y === 0 || y === height - 1 ? "#".repeat(width - 2) : ".".repeat(width - 2);
    rows.push("#" + inner + "#");
  }
  rows[1] = "#@" + rows[1].slice(2);
  return { name: "my-home", description: "drawn in the page", rows, rooms: { room: [1, 1] },
           objects: {}, agent: { direction: "random" } };
}

function setupEditor() {
  const canvas = $("map");
  let down = false;
  canvas.addEventListener("mousedown", (e) => { down = true; dragLetter = null; paint(...cellOf(e), true); });
  canvas.addEventListener("mousemove", (e) => { if (down) paint(...cellOf(e), false); });
  window.addEventListener("mouseup", () => { down = false; dragLetter = null; });
  document.querySelectorAll(".tool").forEach((button) => button.addEventListener("click", () => {
    state.tool = button.dataset.tool;
    document.querySelectorAll(".tool").forEach((b) => b.classList.toggle("active", b === button));
  }));
  document.querySelector('.tool[data-tool="wall"]').classList.add("active");
}
