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
    const reveal = () => vscode.postMessage({ type: "reveal", range: n.range });
    node.addEventListener("click", reveal);
    node.addEventListener("keydown", (e) => { if (e.key === "Enter") reveal(); });
  }
  function render(graph, file) {
    graphEl.textContent = "";
    titleEl.textContent = file || "";
    stateEl.textContent = graph.notBehaviorTree ? "not a BehaviorTree.CPP file" : graph.wellFormed ? "" : "the XML is not well-formed: showing what could be read";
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
  window.addEventListener("message", (e) => {
    const m = e.data;
    if (m.type === "graph") render(m.graph, m.file);
    else if (m.type === "error") stateEl.textContent = "error: " + m.message;
  });
  vscode.postMessage({ type: "ready" });
})();
