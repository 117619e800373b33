// What every part of the page shares: this tab's session, the API, the scene model.
"use strict";
const T = 48; // pixels per map cell, as the server renders the map (render?tile=48)
const state = {
  session: null, meta: null, model: null, valid: null, text: "", render: null,
  version: 0, plan: null, step: null, tool: "wall", error: null, episode: null,
};

function sessionId() {
  // kept in this tab's session storage: a reload keeps it, another tab draws its own
  let id = sessionStorage.getItem("taskdecomp-session");
  if (!id || !/^[0-9a-f]{32}$/.test(id)) {
    const bytes = new Uint8Array(16);
    crypto.getRandomValues(bytes);
    id = Array.from(bytes, (b) => b.toString(16).padStart(2, "0")).join("");
    sessionStorage.setItem("taskdecomp-session", id);
  }
  return id;
}

function api(path) { return `/api/s/${state.session}/${path}`; }

async function getJSON(url) {
  const response = await fetch(url);
  return response.json();
}

async function postJSON(url, body) {
  const response = await fetch(url, {
    method: "POST", headers: { "Content-Type": "application/json" }, body: JSON.stringify(body),
  });
  return response.json();
}

function $(id) { return document.getElementById(id); }

function el(tag, attrs = {}, ...children) {
  const node = document.createElement(tag);
  for (const [key, value] of Object.entries(attrs)) {
    if (key === "on") for (const [ev, fn] of Object.entries(value)) node.addEventListener(ev, fn);
    else if (key === "text") node.textContent = value;
    else node.setAttribute(key, value);
  }
  for (const child of children) node.append(child);
  return node;
}

function showError(id, message) {
  const box = $(id);
  box.hidden = !message;
  box.textContent = message || "";
}

// at once when nothing is asked yet, else once more when the answer in flight comes back:
// each change is answered without waiting for a pause, and typing never piles up requests
function latest(fn) {
  let running = false, again = false;
  const run = async () => {
    if (running) { again = true; return; }
    running = true;
    try { await fn(); } finally {
      running = false;
      if (again) { again = false; run(); }
    }
  };
  return run;
}

// which letters the map may still use for a new object
function freeLetter() {
  const used = new Set(Object.keys(state.model.objects));
  for (const row of state.model.rows) for (const ch of row) used.add(ch);
  for (const ch of "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz") if (!used.has(ch)) return ch;
  return null;
}

function uniqueName(base) {
  const names = new Set(Object.entries(state.model.objects).map(([k, o]) => o.name || k));
  for (const r of Object.keys(state.model.rooms)) names.add(r);
  if (!names.has(base)) return base;
  for (let i = 2; ; i++) if (!names.has(`${base} ${i}`)) return `${base} ${i}`;
}
