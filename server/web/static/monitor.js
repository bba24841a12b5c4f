// The ribfarm web monitor: reads the state from /api/v1 once, then follows one event stream
// (/api/v1/events); it never polls. Every text from the farm (job names, logs, errors, host
// names) goes into the page as textContent, never as markup.
"use strict";

const page = {
  jobs: new Map(),      // id -> job JSON
  job: null,            // the selected job's detail JSON
  frame: null,          // the selected frame's number
};

function $(selector) { return document.querySelector(selector); }

// An element with attributes and children; strings become text nodes.
function el(tag, attributes = {}, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attributes)) {
    if (k === "className") e.className = v;
    else if (k === "dataset") Object.assign(e.dataset, v);
    else e.setAttribute(k, v);
  }
  for (const c of children) e.append(c instanceof Node ? c : document.createTextNode(String(c)));
  return e;
}

async function api(path, options = {}) {
  const response = await fetch(path, { credentials: "same-origin", ...options });
  const body = await response.json().catch(() => ({}));
  if (!response.ok) throw new Error(body.error || response.status + " " + response.statusText);
  return body;
}

function say(text) { $("#message").textContent = text; }

function duration(seconds) {
  if (seconds === null || seconds === undefined) return "";
  const s = Math.round(seconds);
  if (s < 60) return s + " s";
  if (s < 3600) return Math.floor(s / 60) + " min " + (s % 60) + " s";
  return Math.floor(s / 3600) + " h " + Math.floor((s % 3600) / 60) + " min";
}

function bar(fraction) {
  const inner = el("span");
  inner.style.width = (100 * Math.max(0, Math.min(1, fraction))).toFixed(1) + "%";
  return el("span", { className: "bar" }, inner);
}

// ---- jobs ----

function jobRow(job) {
  const row = el("tr", { dataset: { jobId: job.id, state: job.state } },
    el("td", {}, job.id),
    el("td", {}, job.name),
    el("td", { className: "state-" + job.state }, job.state),
    el("td", { className: "progress" }, bar(job.progress), " " + Math.floor(job.progress * 100) + "%"),
    el("td", {}, job.frames.done + "/" + job.frames.total + (job.frames.failed ? " (" + job.frames.failed + " failed)" : "")),
    el("td", { className: "eta" }, duration(job.eta_seconds)),
    el("td", {}, job.priority));
  if (page.job && page.job.id === job.id) row.classList.add("selected");
  row.addEventListener("click", () => selectJob(job.id));
  return row;
}

function showJob(job) {
  page.jobs.set(job.id, job);
  const body = $("#jobs tbody");
  const row = jobRow(job);
  const old = body.querySelector(`tr[data-job-id="${job.id}"]`);
  if (old) old.replaceWith(row);
  else body.prepend(row);  // newest first
  if (page.job && page.job.id === job.id) {
    Object.assign(page.job, job);
    showJobSummary();
  }
}

function showJobs(jobs) {
  $("#jobs tbody").replaceChildren();
  page.jobs.clear();
  for (const job of jobs) showJob(job);
}

function showJobSummary() {
  const job = page.job;
  $("#job-title").textContent = "Job " + job.id + ": " + job.name;
  $("#job-summary").replaceChildren(
    el("span", { className: "state-" + job.state, id: "job-state" }, job.state), " ",
    bar(job.progress), " ",
    job.tasks.done + " of " + job.tasks.total + " tasks, " + job.tasks.running + " running; " +
      job.frames.done + " of " + job.frames.total + " frames; " + duration(job.seconds) +
      (job.eta_seconds !== null ? ", about " + duration(job.eta_seconds) + " left" : ""));
  $("#job-error").textContent = job.error;
  if (document.activeElement !== $("#priority")) $("#priority").value = job.priority;
}

async function selectJob(id) {
  try {
    const [job, log] = await Promise.all([api("/api/v1/jobs/" + id), api("/api/v1/jobs/" + id + "/log")]);
    page.job = job;
    if (!job.frames_list.some(f => f.number === page.frame)) page.frame = null;
    $("#job-panel").hidden = false;
    for (const row of document.querySelectorAll("#jobs tbody tr"))
      row.classList.toggle("selected", Number(row.dataset.jobId) === id);
    showJobSummary();
    showFrames();
    $("#log").textContent = log.lines.join("\n");
  } catch (e) {
    say(e.message);
  }
}

// ---- frames, buckets ----

function thumbnailUrl(frame) {
  // The written files' count in the address: a frame written again is fetched again.
  return "/api/v1/jobs/" + page.job.id + "/frames/" + frame.number + "/thumbnail?files=" + frame.files.length;
}

function frameCard(frame) {
  const picture = frame.state === "done" && frame.files.length
    ? el("img", { className: "thumb", src: thumbnailUrl(frame), alt: "frame " + frame.number })
    : el("div", { className: "pending" }, frame.state + " " + frame.tasks_done + "/" + frame.tasks);
  const card = el("div", { className: "frame", dataset: { frame: frame.number, state: frame.state } },
    picture, el("div", { className: "caption state-" + frame.state }, "frame " + frame.number + " · " + frame.state));
  if (frame.number === page.frame) card.classList.add("selected");
  card.addEventListener("click", () => selectFrame(frame.number));
  return card;
}

function showFrames() {
  $("#frames").replaceChildren(...page.job.frames_list.map(frameCard));
  showFrame();
}

function selectedFrame() { return page.job && page.job.frames_list.find(f => f.number === page.frame); }

function showFrame() {
  const frame = selectedFrame();
  $("#frame-panel").hidden = !frame;
  if (!frame) return;
  for (const card of document.querySelectorAll("#frames .frame"))
    card.classList.toggle("selected", Number(card.dataset.frame) === frame.number);
  $("#frame-title").textContent = "Frame " + frame.number + ": " + frame.state + ", " + frame.tasks_done + " of " +
    frame.tasks + " buckets" + (frame.waiting ? "; waiting for " + frame.waiting : "");
  $("#retry").hidden = frame.state !== "failed";
  const map = $("#bucket-map");
  map.replaceChildren(...frame.task_list.map(task => {
    const [x0, x1, y0, y1] = task.crop;
    const b = el("div", { className: "bucket", dataset: { task: task.id, state: task.state }, title: "task " + task.id });
    Object.assign(b.style, { left: 100 * x0 + "%", width: 100 * (x1 - x0) + "%", top: 100 * y0 + "%", height: 100 * (y1 - y0) + "%" });
    return b;
  }));
  $("#tasks tbody").replaceChildren(...frame.task_list.map(task => el("tr", { dataset: { task: task.id } },
    el("td", {}, task.id),
    el("td", { className: "state-" + task.state }, task.state),
    el("td", {}, task.attempts),
    el("td", {}, task.workers.join(", ")),
    el("td", { className: "errors" }, task.errors.join("\n")))));
}

async function selectFrame(number) {
  page.frame = number;
  await selectJob(page.job.id);  // the frame's tasks as they are now
}

// ---- workers ----

function showWorkers(workers) {
  $("#workers tbody").replaceChildren(...workers.map(w => el("tr", { dataset: { worker: w.id } },
    el("td", {}, w.host), el("td", {}, w.id), el("td", {}, w.cores),
    el("td", {}, w.task_ids.length ? "task " + w.task_ids.join(", ") : "idle"),
    el("td", {}, w.tasks_done), el("td", {}, w.tasks_failed),
    el("td", { className: "errors" }, w.recent_errors.join("\n")))));
}

// ---- actions ----

async function act(action) {
  if (!page.job) return;
  let body;
  if (action === "priority") body = JSON.stringify({ priority: Number($("#priority").value) });
  if (action === "retry") body = JSON.stringify({ frame: page.frame });
  if (action === "cancel" && !confirm("Cancel job " + page.job.id + "?")) return;
  try {
    await api("/api/v1/jobs/" + page.job.id + "/" + action,
              { method: "POST", headers: { "Content-Type": "application/json" }, body });
    say("");
  } catch (e) {
    say(e.message);
  }
}

for (const button of document.querySelectorAll("button[data-action]"))
  button.addEventListener("click", () => act(button.dataset.action));

// ---- the event stream ----

async function reloadAll() {
  try {
    const [jobs, workers] = await Promise.all([api("/api/v1/jobs"), api("/api/v1/workers")]);
    showJobs(jobs.jobs);
    showWorkers(workers.workers);
    if (page.job) await selectJob(page.job.id);
    else if (jobs.jobs.length) await selectJob(jobs.jobs[jobs.jobs.length - 1].id);
  } catch (e) {
    say(e.message);
  }
}

function onFrame(event) {
  if (!page.job || event.job !== page.job.id) return;
  const frame = page.job.frames_list.find(f => f.number === event.frame);
  if (!frame) return selectJob(page.job.id);  // a frame that arrived since (a RIB stream)
  const wasSelected = frame.number === page.frame;
  frame.state = event.state;
  frame.tasks_done = event.tasks_done;
  // A written frame's files and its tasks' final states come with its detail.
  if (event.state === "done" || event.state === "failed") return selectJob(page.job.id);
  const card = document.querySelector(`#frames .frame[data-frame="${frame.number}"]`);
  if (card) card.replaceWith(frameCard(frame));
  if (wasSelected) $("#frame-title").textContent = "Frame " + frame.number + ": " + frame.state + ", " +
    frame.tasks_done + " of " + frame.tasks + " buckets";
}

function onTile(event) {
  if (!page.job || event.job !== page.job.id) return;
  const frame = page.job.frames_list.find(f => f.number === event.frame);
  const task = frame && frame.task_list.find(t => t.id === event.task);
  if (task) {
    task.state = event.state;
    task.attempts = event.attempts;
    if (event.state !== "running") task.workers = [];
  }
  if (event.frame !== page.frame) return;
  const bucket = document.querySelector(`#bucket-map .bucket[data-task="${event.task}"]`);
  if (bucket) bucket.dataset.state = event.state;
  const row = document.querySelector(`#tasks tr[data-task="${event.task}"]`);
  if (row) {
    row.children[1].textContent = event.state;
    row.children[1].className = "state-" + event.state;
    row.children[2].textContent = event.attempts;
    if (event.state !== "running") row.children[3].textContent = "";
  }
}

function connect() {
  const events = new EventSource("/api/v1/events");
  events.onopen = () => {
    $("#connection").dataset.state = "open";
    $("#connection").textContent = "live";
    reloadAll();  // what happened while it was not listening
  };
  events.onerror = () => {
    $("#connection").dataset.state = "lost";
    $("#connection").textContent = "reconnecting";
  };
  const on = (type, handle) => events.addEventListener(type, e => handle(JSON.parse(e.data)));
  on("job", job => {
    const known = page.jobs.has(job.id);
    showJob(job);
    if (!known && !page.job) selectJob(job.id);
  });
  on("frame", onFrame);
  on("tile", onTile);
  on("workers", data => showWorkers(data.workers));
}

connect();
