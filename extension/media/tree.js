// Draws Treewright's tree graph (from the server's treewright.server.treeGraph) as SVG.
// No external resources; runs under the panel's strict CSP.
(function () {
  const vscode = acquireVsCodeApi();
  const SVG = "http://www.w3.org/2000/svg";
  const CATS = ["Control", "Decorator", "Action", "Condition", "SubTree", "Unknown"];
  const GAP_X = 16, GAP_Y = 36, LINE = 14, HEAD = 20, MAX_PORTS = 6, CHAR = 6.6;
  const graphEl = document.getElementById("graph");
  const stateEl = document.getElementById("state");
  const titleEl = document.getElementById("title");
  const legend = document.getElementById("legend");
  legend.innerHTML = CATS.map((c) => `<span class="chip cat-${c}">${c}</span>`).join("");
  // Live monitor and replay (the "Live tree" panel): node status colours, breakpoints, blackboard, timeline.
  const STATUSES = ["IDLE", "RUNNING", "SUCCESS", "FAILURE", "SKIPPED"];
  const byUid = new Map(); // uid -> <g> of the drawn node
  let status = {}; // uid -> {status, last}
  let live = false;
  let timeline = null; // {transitions, duration, robot_path}
  let cursor = 0, playing = null, speed = 1;
  const SLIDER = 10000; // slider positions over a replay's duration
  const breakpoints = new Set();

  function el(tag, attrs, parent) {
    const e = document.createElementNS(SVG, tag);
    for (const k in attrs) e.setAttribute(k, attrs[k]);
    if (parent) parent.appendChild(e);
    return e;
  }
  function label(n) {
    return n.name ? `${n.type} "${n.name}"` : n.type;
  }
  function portText(p) {
    const arrow = p.direction === "output" ? "→" : p.direction === "inout" ? "⇄" : p.direction === "input" ? "←" : "·";
    const s = `${arrow} ${p.name} = ${p.value}`;
    return s.length > 42 ? s.slice(0, 41) + "…" : s;
  }
  function measure(n) {
    const ports = n.ports || [];
    const shown = ports.slice(0, MAX_PORTS).map(portText);
    if (ports.length > MAX_PORTS) shown.push(`… ${ports.length - MAX_PORTS} more`);
    n._lines = shown;
    const w = Math.max(label(n).length * (CHAR + 0.6), ...shown.map((s) => s.length * CHAR), 60) + 16;
    n._w = Math.min(w, 320);
    n._h = HEAD + shown.length * LINE + (shown.length ? 6 : 0);
    (n.children || []).forEach(measure);
    const kids = n.children || [];
    const kw = kids.reduce((a, k) => a + k._tw, 0) + Math.max(0, kids.length - 1) * GAP_X;
    n._tw = Math.max(n._w, kw);
  }
  function depthHeights(n, d, hs) {
    hs[d] = Math.max(hs[d] || 0, n._h);
    (n.children || []).forEach((k) => depthHeights(k, d + 1, hs));
    return hs;
  }
  function place(n, x, d, ys) {
    n._x = x + n._tw / 2 - n._w / 2;
    n._y = ys[d];
    const kids = n.children || [];
    const kw = kids.reduce((a, k) => a + k._tw, 0) + Math.max(0, kids.length - 1) * GAP_X;
    let cx = x + (n._tw - kw) / 2;
    kids.forEach((k) => {
      place(k, cx, d + 1, ys);
      cx += k._tw + GAP_X;
    });
  }
  function draw(n, g) {
    (n.children || []).forEach((k) => {
      const x1 = n._x + n._w / 2, y1 = n._y + n._h, x2 = k._x + k._w / 2, y2 = k._y, my = (y1 + y2) / 2;
      el("path", { d: `M${x1},${y1} C${x1},${my} ${x2},${my} ${x2},${y2}`, class: "edge" }, g);
      draw(k, g);
    });
    const cat = n.category === "Tree" || CATS.includes(n.category) ? n.category : "Unknown";
    const node = el("g", { class: `node cat-${cat}${n.known === false ? " unknown" : ""}`, transform: `translate(${n._x},${n._y})`, tabindex: "0" }, g);
    node.dataset.type = n.type;
    if (n.uid !== undefined) {
      node.dataset.uid = String(n.uid);
      byUid.set(n.uid, node);
      if (breakpoints.has(n.uid)) node.classList.add("bp");
    }
    el("rect", { width: n._w, height: n._h, rx: 5, class: "box" }, node);
    el("rect", { width: n._w, height: HEAD, rx: 5, class: "head" }, node);
    const t = el("text", { x: 8, y: 14, class: "title" }, node);
    t.textContent = label(n);
    n._lines.forEach((s, i) => {
      const pt = el("text", { x: 8, y: HEAD + 12 + i * LINE, class: "port" }, node);
      pt.textContent = s;
    });
    const tip = el("title", {}, node);
    tip.textContent = `${n.category}${n.known === false ? " (not in any palette)" : ""}: ${label(n)}`;
    const reveal = () => n.range ? vscode.postMessage({ type: "reveal", range: n.range }) :
      live && (stateEl.textContent = `${label(n)} is not in the open file (no element with the same tree and node IDs)`);
    node.addEventListener("click", reveal);
    if (live && n.uid !== undefined && !timeline) {
      node.addEventListener("contextmenu", (e) => {
        e.preventDefault();
        const on = !breakpoints.has(n.uid);
        if (on) breakpoints.add(n.uid); else breakpoints.delete(n.uid);
        node.classList.toggle("bp", on);
        vscode.postMessage({ type: "breakpoint", uid: n.uid, action: on ? "set" : "clear" });
      });
    }
    node.addEventListener("keydown", (e) => { if (e.key === "Enter") reveal(); });
  }
  function render(graph, file) {
    graphEl.textContent = "";
    titleEl.textContent = file || "";
    stateEl.textContent = graph.tooLarge ? (graph.message || "the file is too large to show")
      : graph.notBehaviorTree ? "not a BehaviorTree.CPP file"
      : (graph.wellFormed ? "" : "the XML is not well-formed: showing what could be read")
        + (graph.truncated ? (graph.wellFormed ? "" : "; ") + "a large file: showing its first 10,000 nodes" : "");
    if (!graph.trees || !graph.trees.length) {
      const p = document.createElement("p");
      p.className = "empty";
      p.textContent = "No <BehaviorTree> in this file yet.";
      graphEl.appendChild(p);
      return;
    }
    for (const tree of graph.trees) {
      const root = { type: tree.id || "(no ID)", name: null, category: "Tree", ports: [], children: tree.children || [], range: tree.range, known: true };
      measure(root);
      const hs = depthHeights(root, 0, []);
      const ys = [];
      hs.reduce((y, h, i) => ((ys[i] = y), y + h + GAP_Y), 8);
      place(root, 8, 0, ys);
      const height = ys[ys.length - 1] + hs[hs.length - 1] + 8;
      const section = document.createElement("section");
      section.className = "tree" + (tree.id === graph.main ? " main" : "");
      const h = document.createElement("h3");
      h.textContent = `${tree.id || "(no ID)"}${tree.id === graph.main ? "  (main)" : ""}`;
      section.appendChild(h);
      const svg = el("svg", { width: root._tw + 16, height, class: "graph" });
      draw(root, el("g", {}, svg));
      section.appendChild(svg);
      graphEl.appendChild(section);
    }
  }
  function paint(uid) {
    const node = byUid.get(uid);
    if (!node) return;
    const s = status[uid] || { status: "IDLE", last: null };
    STATUSES.forEach((k) => node.classList.remove("st-" + k));
    node.classList.remove("faded");
    if (s.status !== "IDLE") node.classList.add("st-" + s.status);
    else if (s.last) node.classList.add("st-" + s.last, "faded");
    node.dataset.status = s.status + (s.last ? "/" + s.last : "");
  }
  function setState(st) {
    status = {};
    for (const k in st || {}) status[Number(k)] = st[k];
    byUid.forEach((_, uid) => paint(uid));
  }
  function apply(t) {
    const s = status[t.uid] || (status[t.uid] = { status: "IDLE", last: null });
    s.last = t.status === "IDLE" && (t.previous === "SUCCESS" || t.previous === "FAILURE") ? t.previous : null;
    s.status = t.status;
    paint(t.uid);
  }
  function stateAt(t) { // replay: every node's status after the transitions at or before t
    status = {};
    for (const x of timeline.transitions) {
      if (x.t > t) break;
      apply(x);
    }
    byUid.forEach((_, uid) => paint(uid));
    const slider = document.getElementById("cursor");
    if (slider) {
      slider.value = String(timeline.duration > 0 ? Math.round((t / timeline.duration) * SLIDER) : 0);
      slider.dataset.t = String(t); // the exact time cursor (the slider's position is rounded)
    }
    const tl = document.getElementById("time");
    if (tl) tl.textContent = `${t.toFixed(3)} s / ${timeline.duration.toFixed(3)} s`;
    drawRobot(t);
  }
  function drawRobot(t) {
    const plot = document.getElementById("plot");
    const path = (timeline && timeline.robot_path) || [];
    if (!plot || !path.length) return;
    plot.hidden = false;
    if (!plot.firstChild) {
      const xs = path.map((p) => p[1]), ys = path.map((p) => p[2]);
      const x0 = Math.min(...xs), x1 = Math.max(...xs), y0 = Math.min(...ys), y1 = Math.max(...ys);
      const sc = 180 / Math.max(x1 - x0, y1 - y0, 1e-6);
      plot._map = (p) => [10 + (p[1] - x0) * sc, 190 - (p[2] - y0) * sc];
      const svg = el("svg", { width: 200, height: 200, viewBox: "0 0 200 200", class: "robot" }, plot);
      el("polyline", { points: path.map((p) => plot._map(p).join(",")).join(" "), class: "robot-path" }, svg);
      plot._dot = el("circle", { r: 5, class: "robot-dot" }, svg);
    }
    let k = 0;
    while (k + 1 < path.length && path[k + 1][0] <= t) k++;
    const [cx, cy] = plot._map(path[k]);
    plot._dot.setAttribute("cx", cx);
    plot._dot.setAttribute("cy", cy);
  }
  function step(dir) {
    const tr = timeline.transitions;
    if (dir > 0) {
      const nx = tr.find((x) => x.t > cursor + 1e-9);
      cursor = nx ? nx.t : timeline.duration;
    } else {
      let pv = 0;
      for (const x of tr) { if (x.t < cursor - 1e-9) pv = x.t; else break; }
      cursor = pv;
    }
    stateAt(cursor);
  }
  function play(on) {
    const btn = document.getElementById("play");
    if (playing) { clearInterval(playing); playing = null; }
    if (btn) btn.textContent = on ? "Pause" : "Play";
    if (!on) return;
    if (cursor >= timeline.duration) cursor = 0;
    let last = performance.now();
    playing = setInterval(() => {
      const now = performance.now();
      cursor = Math.min(timeline.duration, cursor + ((now - last) / 1000) * speed);
      last = now;
      stateAt(cursor);
      if (cursor >= timeline.duration) play(false);
    }, 50);
  }
  function setupTimeline(m) {
    play(false);
    timeline = { transitions: m.transitions || [], duration: m.duration || 0, robot_path: m.robot_path || [] };
    const c = document.getElementById("controls");
    if (!c) return;
    c.hidden = false;
    // The slider runs over whole positions 0..SLIDER, so its end is the log's end exactly (a range in
    // seconds snaps to its step and stopped short of the last transitions of a short log).
    const slider = document.getElementById("cursor");
    slider.min = "0";
    slider.max = String(SLIDER);
    slider.step = "1";
    slider.oninput = () => {
      play(false);
      const v = Number(slider.value);
      cursor = v >= SLIDER ? timeline.duration : (v / SLIDER) * timeline.duration;
      stateAt(cursor);
    };
    const plot = document.getElementById("plot");
    if (plot) { plot.textContent = ""; plot.hidden = true; } // a new replay draws its own robot path (or none)
    document.getElementById("play").onclick = () => play(!playing);
    document.getElementById("back").onclick = () => { play(false); step(-1); };
    document.getElementById("fwd").onclick = () => { play(false); step(1); };
    document.getElementById("speed").onchange = (e) => { speed = Number(e.target.value) || 1; };
    cursor = 0;
    stateAt(0);
    placeSide();
  }
  // The robot plot and the blackboard float on the right, below the toolbar, the breakpoint bar and the
  // timeline (over them they took the clicks meant for the speed menu or a breakpoint's buttons).
  function placeSide() {
    const side = document.getElementById("side");
    if (!side) return;
    let y = 0;
    for (const id of ["toolbar", "break", "controls", "legend"]) {
      const e = document.getElementById(id);
      if (e && !e.hidden) y = Math.max(y, e.getBoundingClientRect().bottom);
    }
    side.style.top = `${Math.round(y + 8)}px`;
  }
  window.addEventListener("resize", placeSide);
  function showBreakpoint(m) {
    const bar = document.getElementById("break");
    if (!bar) return;
    bar.hidden = false;
    bar.textContent = "";
    const msg = document.createElement("span");
    msg.textContent = `Stopped before [${m.uid}] ${m.name}: `;
    bar.appendChild(msg);
    for (const [action, text] of [["continue", "Continue"], ["success", "Return SUCCESS"], ["failure", "Return FAILURE"]]) {
      const b = document.createElement("button");
      b.textContent = text;
      b.onclick = () => { bar.hidden = true; placeSide(); vscode.postMessage({ type: "breakpoint", uid: m.uid, action }); };
      bar.appendChild(b);
    }
    placeSide();
  }
  window.addEventListener("message", (e) => {
    const m = e.data;
    if (m.type === "graph") {
      live = !!m.live;
      if (live && timeline) {
        play(false);
        timeline = null;
        const c = document.getElementById("controls");
        if (c) c.hidden = true;
        const plot = document.getElementById("plot");
        if (plot) { plot.textContent = ""; plot.hidden = true; }
      }
      // breakpoints: the ones the publisher holds (a reconnect, another tree); a replay has none
      breakpoints.clear();
      if (live) (m.breakpoints || []).forEach((u) => breakpoints.add(Number(u)));
      const bar = document.getElementById("break");
      if (bar && !live) bar.hidden = true;
      const bb = document.getElementById("bb");
      if (bb && !live) bb.hidden = true; // a replay has no blackboard (the live one would be stale)
      byUid.clear();
      render(m.graph, m.file);
      if (m.state) setState(m.state);
      else byUid.forEach((_, uid) => paint(uid));
      if (m.note !== undefined) stateEl.textContent = m.note;
      placeSide();
    } else if (m.type === "transitions") m.items.forEach(apply);
    else if (m.type === "timeline") setupTimeline(m);
    else if (m.type === "blackboard") {
      const bb = document.getElementById("bb");
      if (bb) { bb.hidden = false; bb.querySelector("pre").textContent = JSON.stringify(m.data, null, 1); }
    } else if (m.type === "breakpoint") showBreakpoint(m);
    else if (m.type === "note") stateEl.textContent = m.message;
    else if (m.type === "error") stateEl.textContent = "error: " + m.message;
  });
  vscode.postMessage({ type: "ready" });
})();
