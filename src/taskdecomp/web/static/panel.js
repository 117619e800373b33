// The panel beside the map: the scene's name, the rooms, each object's name, kind, colour,
// state and what it is in or on; opening, uploading, starting and saving scenes.
"use strict";

function options(select, values, chosen) {
  select.replaceChildren(...values.map((v) => el("option", { value: v, text: v })));
  if (chosen !== undefined) select.value = chosen;
  return select;
}

function input(field, value, onChange, cls = "") {
  const node = el("input", { "data-field": field, class: cls });
  node.value = value ?? "";
  node.addEventListener("input", () => onChange(node.value));
  return node;
}

function holders() {
  return Object.entries(state.model.objects)
    .filter(([, o]) => state.meta.kinds[o.kind] && state.meta.kinds[o.kind].holds)
    .map(([k, o]) => o.name || k);
}

function renameKey(table, oldKey, newKey) {
  // keep the order of the entries while renaming one
  const entries = Object.entries(state.model[table]).map(([k, v]) => [k === oldKey ? newKey : k, v]);
  state.model[table] = Object.fromEntries(entries);
}

function drawRooms() {
  const rows = Object.entries(state.model.rooms).map(([name, cell]) => {
    const key = { current: name };
    const nameInput = input(`rooms.${name}`, name, (v) => {
      if (!v || v in state.model.rooms) return;
      renameKey("rooms", key.current, v); key.current = v; nameInput.dataset.field = `rooms.${v}`;
      changed(false);
    });
    const coord = (i) => input(`rooms.${name}.${i}`, cell[i], (v) => {
      state.model.rooms[key.current][i] = Number(v); changed(false);
    }, "num");
    const remove = el("button", { text: "x", title: "forget this room's name",
      on: { click: () => { delete state.model.rooms[key.current]; changed(); } } });
    return el("tr", {}, el("td", {}, nameInput), el("td", {}, "at ", coord(0), coord(1)), el("td", {}, remove));
  });
  $("rooms").replaceChildren(...rows);
}

function drawObjects() {
  const rows = Object.entries(state.model.objects).map(([key, obj]) => {
    const onMap = key.length === 1 && !obj.in && !obj.on;
    const field = `objects.${key}`;
    const cells = [el("td", { class: "muted", text: onMap ? key : "-" })];
    const named = input(`${field}.name`, obj.name || (onMap ? "" : key), (v) => {
      if (onMap) obj.name = v;
      else if (v && !(v in state.model.objects)) { delete obj.name; renameKey("objects", key, v); changed(); return; }
      changed(false);
    });
    const kind = options(el("select", { "data-field": `${field}.kind` }), Object.keys(state.meta.kinds), obj.kind);
    kind.addEventListener("change", () => {
      obj.kind = kind.value;
      const spec = state.meta.kinds[kind.value];
      if (!spec.states.includes(obj.state)) { if (spec.states.length) obj.state = spec.states[0]; else delete obj.state; }
      changed();
    });
    const color = options(el("select", { "data-field": `${field}.color` }), ["", ...state.meta.colors], obj.color || "");
    color.addEventListener("change", () => { obj.color = color.value || undefined; changed(false); });
    const states = state.meta.kinds[obj.kind] ? state.meta.kinds[obj.kind].states : [];
    const st = options(el("select", { "data-field": `${field}.state` }), ["", ...states], obj.state || "");
    st.disabled = !states.length;
    st.addEventListener("change", () => { obj.state = st.value || undefined; changed(false); });
    cells.push(el("td", {}, named), el("td", {}, kind), el("td", {}, color), el("td", {}, st));
    if (!onMap) {
      const relation = obj.on !== undefined ? "on" : "in";
      const rel = options(el("select", { "data-field": `${field}.relation` }), ["in", "on"], relation);
      const holder = options(el("select", { "data-field": `${field}.${relation}` }), holders(), obj[relation]);
      const update = () => { delete obj.in; delete obj.on; obj[rel.value] = holder.value; changed(); };
      rel.addEventListener("change", update); holder.addEventListener("change", update);
      cells.push(el("td", {}, rel, holder));
    } else cells.push(el("td"));
    cells.push(el("td", {}, el("button", { text: "x", title: "remove", on: { click: () => {
      delete state.model.objects[key];
      if (onMap) state.model.rows = state.model.rows.map((r) => r.split(key).join("."));
      changed();
    } } })));
    return el("tr", {}, ...cells);
  });
  $("objects").replaceChildren(...rows);
}

function drawPanel() {
  const m = state.model;
  $("scene-name").value = m.name || "";
  $("scene-description").value = m.description || "";
  options($("agent-direction"), state.meta.directions, (m.agent && m.agent.direction) || "random");
  drawRooms();
  drawObjects();
}

async function listScenes() {
  const scenes = await getJSON(api("scenes"));
  options($("scene-pick"), scenes.bundled.map((s) => s.name), $("scene-pick").value || "medium");
  options($("saved-pick"), scenes.saved);
}

// asked before a scene replaces the painted one that is not saved; false keeps the work
function mayDiscard() {
  return !state.dirty || window.confirm("Discard unsaved changes to this home?");
}

async function openScene(name, source) {
  if (!mayDiscard()) return;
  const answer = await getJSON(api(`scene?name=${encodeURIComponent(name)}&source=${source}`));
  showError("upload-error", answer.ok ? null : answer.error.message);
  if (answer.ok) setModel(answer.model);
}

async function upload(file) {
  if (file.size > 1000000) { showError("upload-error", `${file.name}: over 1,000,000 bytes; a scene file is far smaller`); return; }
  const form = new FormData();
  form.append("file", file);
  const answer = await (await fetch(api("upload"), { method: "POST", body: form })).json();
  showError("upload-error", answer.ok ? null : answer.error.message);
  if (answer.ok) setModel(answer.model);
}

async function save() {
  const answer = await postJSON(api("save"), { name: $("save-name").value, model: state.model });
  $("save-status").textContent = answer.ok ? `saved ${answer.file} (${answer.bytes} bytes)`
    : `not saved: ${answer.error ? answer.error.message : "the loader refuses the scene"}`;
  if (!answer.ok) showFieldError(answer.error);
  else { state.dirty = false; listScenes(); }
}

function setupPanel() {
  $("scene-name").addEventListener("input", (e) => { state.model.name = e.target.value; changed(false); });
  $("scene-description").addEventListener("input", (e) => { state.model.description = e.target.value; changed(false); });
  $("agent-direction").addEventListener("change", (e) => { state.model.agent = { direction: e.target.value }; changed(false); });
  $("add-thing").addEventListener("click", () => {
    const inside = holders()[0];
    const name = uniqueName("thing");
    // on a support, in a container (a support holds nothing "in" it)
    const holder = Object.entries(state.model.objects).find(([k, o]) => (o.name || k) === inside);
    const relation = holder && holder[1].kind === "support" ? "on" : "in";
    state.model.objects[name] = { kind: "movable", color: "green", ...(inside ? { [relation]: inside } : {}) };
    changed();
  });
  $("load-scene").addEventListener("click", () => openScene($("scene-pick").value, "bundled"));
  $("load-saved").addEventListener("click", () => $("saved-pick").value && openScene($("saved-pick").value, "saved"));
  $("upload").addEventListener("change", (e) => {
    if (e.target.files[0] && mayDiscard()) upload(e.target.files[0]);
    e.target.value = ""; // the same file may be chosen again
  });
  $("new-scene").addEventListener("click", () => mayDiscard() && setModel(newModel(Number($("new-width").value), Number($("new-height").value))));
  $("save").addEventListener("click", save);
}

async function start() {
  state.session = sessionId();
  $("session").textContent = `page ${state.session.slice(0, 8)}`;
  state.meta = await getJSON("/api/meta");
  setupEditor(); setupPanel(); setupCommand(); await setupRuns();
  await listScenes();
  const kept = sessionStorage.getItem("taskdecomp-model");
  if (kept) { // the scene this tab was drawing before a reload, unsaved as it was
    const dirty = sessionStorage.getItem("taskdecomp-dirty") === "1";
    setModel(JSON.parse(kept));
    state.dirty = dirty;
    sessionStorage.setItem("taskdecomp-dirty", dirty ? "1" : "");
  }
  else await openScene("medium", "bundled");
  document.body.dataset.ready = "1";
}

window.addEventListener("DOMContentLoaded", start);
