// The blocksim data inspector: a signal tree, stacked dygraphs panels with one shared time axis, a cursor
// readout, a compare view with tolerances, and a study's tables. Its data is the JSON in #inspector-data
// (inspect/page_writer.cpp): times as base64 float64, values as base64 float32.
(function () {
  'use strict';
  const D = JSON.parse(document.getElementById('inspector-data').textContent);

  function bytes(b64) {
    const s = atob(b64);
    const u = new Uint8Array(s.length);
    for (let i = 0; i < s.length; i++) u[i] = s.charCodeAt(i);
    return u.buffer;
  }
  const el = (tag, attrs, text) => {
    const e = document.createElement(tag);
    for (const [k, v] of Object.entries(attrs || {})) e.setAttribute(k, v);
    if (text !== undefined) e.textContent = text;
    return e;
  };
  const fmt = v => (v === null || v === undefined || Number.isNaN(v)) ? '—' : Number(v).toPrecision(7);
  const withUnit = (name, unit) => unit ? name + ' [' + unit + ']' : name;

  // ---- the signals: one per scope column of every run, decoded when first shown ----
  const signals = [];
  D.runs.forEach((run, ri) => run.scopes.forEach((sc, si) => {
    let t = null;
    const time = () => (t = t || new Float64Array(bytes(sc.t)));
    sc.columns.forEach((c, ci) => {
      let y = null;
      signals.push({
        id: 'r' + ri + 's' + si + 'c' + ci, run: run.name, scope: sc.name, name: c.name, unit: c.unit,
        key: sc.name + '/' + c.name, reduced: sc.reduced, src: sc.src, column: ci,
        win: null,  // --serve: the zoomed window's rows {t, y}, in place of the page's envelope
        get t() { return this.win ? this.win.t : time(); },
        get y() { return this.win ? this.win.y : (y = y || new Float32Array(bytes(c.y))); },
      });
    });
  }));
  const byId = new Map(signals.map(s => [s.id, s]));
  const runNames = D.runs.map(r => r.name);

  // The last sample at or before t (what the scope held then); null before the first.
  function sampleAt(s, t) {
    const ts = s.t;
    let lo = 0, hi = ts.length - 1;
    if (hi < 0 || t < ts[0]) return null;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (ts[mid] <= t) lo = mid; else hi = mid - 1;
    }
    return s.y[lo];
  }

  // ---- the tree ----
  const shown = new Set();
  const tree = document.getElementById('tree');
  D.runs.forEach((run, ri) => {
    const rd = el('details', {open: '', 'data-run': run.name});
    rd.appendChild(el('summary', {}, run.name));
    run.scopes.forEach((sc, si) => {
      const sd = el('details', {open: ''});
      const sum = el('summary', {}, sc.name + ' ');
      sum.appendChild(el('span', {class: 'note'}, sc.reduced ? '(' + sc.rows + ' rows, envelope of ' + D.resolution + ')' : '(' + sc.rows + ' rows)'));
      sd.appendChild(sum);
      sc.columns.forEach((c, ci) => {
        const id = 'r' + ri + 's' + si + 'c' + ci;
        const label = el('label', {});
        const box = el('input', {type: 'checkbox', 'data-signal': id});
        box.addEventListener('change', () => show(id, box.checked));
        label.appendChild(box);
        label.appendChild(document.createTextNode(' ' + withUnit(c.name, c.unit)));
        sd.appendChild(label);
      });
      rd.appendChild(sd);
    });
    tree.appendChild(rd);
  });

  // ---- panels: one per scope column name, the runs overlaid ----
  const panels = new Map();  // key -> {div, graph, rows}
  const panelsDiv = document.getElementById('panels');
  let xRange = null;  // the shared zoom, null when not zoomed
  let syncing = false;
  let cursorT = null;

  // Rows [t, y of each signal] over the union of their times (null where a signal has no sample).
  function mergeRows(sigs) {
    const n = sigs.length, idx = new Array(n).fill(0), ts = sigs.map(s => s.t), ys = sigs.map(s => s.y);
    const rows = [];
    for (;;) {
      let t = Infinity;
      for (let k = 0; k < n; k++) if (idx[k] < ts[k].length && ts[k][idx[k]] < t) t = ts[k][idx[k]];
      if (t === Infinity) break;
      const row = [t];
      for (let k = 0; k < n; k++) {
        if (idx[k] < ts[k].length && ts[k][idx[k]] === t) row.push(ys[k][idx[k]++]);
        else row.push(null);
      }
      rows.push(row);
    }
    return rows;
  }

  function onDraw(g, initial) {
    if (syncing || initial) return;
    const r = g.isZoomed('x') ? g.xAxisRange() : null;
    if ((r === null && xRange === null) || (r && xRange && r[0] === xRange[0] && r[1] === xRange[1])) return;
    xRange = r;
    syncing = true;
    for (const p of panels.values()) if (p.graph !== g) p.graph.updateOptions({dateWindow: xRange});
    syncing = false;
    if (D.serve) fetchWindows();
  }

  // --serve: the shown reduced scopes' rows of the zoomed window, from the server at full resolution (or
  // their envelope when still too many); back to the page's envelope when the zoom is reset.
  let windowRequest = 0;
  function fetchWindows() {
    const request = ++windowRequest, range = xRange;
    const scopes = new Map();
    for (const s of signals) if (s.reduced && shown.has(s.id) && !scopes.has(s.src)) scopes.set(s.src, signals.filter(o => o.src === s.src));
    const keys = new Set();
    const redraw = () => { if (request === windowRequest) keys.forEach(updatePanel); };
    if (!range) {
      for (const s of signals) if (s.win) { s.win = null; keys.add(s.key); }
      redraw();
      return;
    }
    const pending = [...scopes.entries()].map(([src, sigs]) =>
      fetch('/window?src=' + encodeURIComponent(src) + '&t0=' + range[0] + '&t1=' + range[1])
        .then(r => r.ok ? r.json() : Promise.reject(new Error('window: HTTP ' + r.status)))
        .then(w => {
          if (request !== windowRequest) return;
          const t = new Float64Array(bytes(w.t));
          for (const s of sigs) { s.win = {t, y: new Float32Array(bytes(w.columns[s.column])), rows: w.rows}; keys.add(s.key); }
        }));
    Promise.all(pending).then(redraw, e => console.warn(e.message));
  }

  function rowAt(rows, t) {
    let lo = 0, hi = rows.length - 1;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (rows[mid][0] <= t) lo = mid; else hi = mid - 1;
    }
    return lo;
  }

  function setCursor(t, from) {
    cursorT = t;
    document.getElementById('cursor-t').textContent = 'cursor: t = ' + fmt(t) + ' s';
    for (const row of document.querySelectorAll('#readout-table tr')) {
      row.querySelector('.val').textContent = fmt(sampleAt(byId.get(row.dataset.signal), t));
    }
    for (const p of panels.values()) if (p.graph !== from && p.rows.length) p.graph.setSelection(rowAt(p.rows, t));
  }

  function updateReadout() {
    const table = document.getElementById('readout-table');
    table.textContent = '';
    for (const s of signals) {
      if (!shown.has(s.id)) continue;
      const tr = el('tr', {'data-signal': s.id});
      tr.appendChild(el('td', {class: 'sig'}, s.run + ': ' + s.key));
      tr.appendChild(el('td', {class: 'val'}, cursorT === null ? '—' : fmt(sampleAt(s, cursorT))));
      tr.appendChild(el('td', {class: 'unit'}, s.unit));
      table.appendChild(tr);
    }
  }

  function updatePanel(key) {
    const sigs = signals.filter(s => s.key === key && shown.has(s.id));
    let p = panels.get(key);
    if (p) {
      p.graph.destroy();
      if (!sigs.length) { p.div.remove(); panels.delete(key); return; }
    } else {
      if (!sigs.length) return;
      const div = el('div', {class: 'panel', 'data-key': key});
      const units = [...new Set(sigs.map(s => s.unit).filter(u => u))];
      div.appendChild(el('div', {class: 'panel-title'}, withUnit(key, units.join(', '))));
      div.appendChild(el('div', {class: 'graph'}));
      div.appendChild(el('div', {class: 'legend'}));
      p = {div, graph: null, rows: []};
      panels.set(key, p);
      // panels in the order of the tree's signals
      const order = [...new Set(signals.map(s => s.key))];
      const after = [...panelsDiv.children].find(c => order.indexOf(c.dataset.key) > order.indexOf(key));
      panelsDiv.insertBefore(div, after || null);
    }
    p.rows = mergeRows(sigs);
    const unit = sigs[0].unit;
    p.graph = new Dygraph(p.div.querySelector('.graph'), p.rows, {
      labels: ['t'].concat(sigs.map(s => s.run)),
      labelsDiv: p.div.querySelector('.legend'), legend: 'always', labelsSeparateLines: false,
      // the same label widths in every panel, so that their time axes line up to the pixel
      connectSeparatedPoints: true, xlabel: 't [s]', ylabel: unit || '\u00a0', axes: {y: {axisLabelWidth: 60}},
      dateWindow: xRange,
      drawCallback: onDraw,
      highlightCallback: (e, x) => setCursor(x, p.graph),
      valueFormatter: v => fmt(v),
    });
  }

  function show(id, on) {
    const s = byId.get(id);
    if (!s) throw new Error('no signal ' + id);
    if (on) shown.add(id); else shown.delete(id);
    const box = document.querySelector('#tree input[data-signal="' + id + '"]');
    if (box) box.checked = on;
    updatePanel(s.key);
    updateReadout();
    // a new panel may have brought the scroll bar in, narrowing the others' room: measure them again
    for (const p of panels.values()) p.graph.resize();
  }

  function zoom(x0, x1) {
    const first = panels.values().next().value;
    if (!first) return;
    first.graph.updateOptions({dateWindow: [x0, x1]});
    xRange = null;
    onDraw(first.graph, false);
  }

  // ---- compare: each signal of run A against the same scope column of run B ----
  // B is read at A's times by linear interpolation (exact where the times are the same); |A - B| fails where
  // it exceeds max(abs, rel * |A|), Simulink's tolerance rule.
  function compareRuns(a, b, abs, rel) {
    const B = new Map(signals.filter(s => s.run === b).map(s => [s.key, s]));
    const out = [];
    for (const sa of signals) {
      if (sa.run !== a || !B.has(sa.key)) continue;
      const sb = B.get(sa.key), ta = sa.t, ya = sa.y, tb = sb.t, yb = sb.y;
      let j = 0, maxd = 0, at = null, pass = true, n = 0;
      const diff = [];
      for (let i = 0; i < ta.length; i++) {
        const t = ta[i];
        if (t < tb[0] || t > tb[tb.length - 1]) continue;
        while (j + 1 < tb.length && tb[j + 1] <= t) j++;
        let vb = yb[j];
        if (tb[j] !== t && j + 1 < tb.length) vb = yb[j] + (yb[j + 1] - yb[j]) * (t - tb[j]) / (tb[j + 1] - tb[j]);
        const d = ya[i] - vb, ad = Math.abs(d);
        const tol = Math.max(abs, rel * Math.abs(ya[i]));
        if (ad > tol || Number.isNaN(d)) pass = false;
        if (ad > maxd || (at === null && n === 0)) { maxd = ad; at = t; }
        diff.push([t, d, tol]);
        n++;
      }
      out.push({key: sa.key, unit: sa.unit, a: sa.id, b: sb.id, maxAbsDiff: maxd, at, pass: pass && n > 0, points: n, diff});
    }
    return out;
  }

  const cmpA = document.getElementById('cmp-a'), cmpB = document.getElementById('cmp-b');
  runNames.forEach((r, i) => { cmpA.appendChild(el('option', {value: r}, r)); cmpB.appendChild(el('option', {value: r}, r)); if (i === 1) cmpB.value = r; });
  let cmpGraphs = [];

  function renderCompare() {
    const a = cmpA.value, b = cmpB.value;
    const abs = Number(document.getElementById('cmp-abs').value), rel = Number(document.getElementById('cmp-rel').value);
    const summary = document.getElementById('cmp-summary'), table = document.getElementById('cmp-table');
    table.textContent = '';
    cmpGraphs.forEach(g => g.destroy());
    cmpGraphs = [];
    document.getElementById('cmp-plots').textContent = '';
    summary.className = '';
    if (!(abs >= 0) || !(rel >= 0)) {
      summary.className = 'error';
      summary.textContent = 'the tolerances must be numbers >= 0';
      return [];
    }
    const res = compareRuns(a, b, abs, rel);
    if (!res.length) {
      summary.className = 'error';
      summary.textContent = 'runs ' + a + ' and ' + b + ' have no common signal (the same scope and column name)';
      return res;
    }
    const failed = res.filter(r => !r.pass).length;
    summary.textContent = res.length + ' common signals, ' + failed + ' outside the tolerance (|A - B| > max(' + abs + ', ' + rel + ' |A|))';
    const head = el('tr');
    ['signal', 'max |A - B|', 'at t [s]', 'result'].forEach(h => head.appendChild(el('th', {}, h)));
    table.appendChild(head);
    res.forEach(r => {
      const tr = el('tr', {class: r.pass ? 'pass' : 'fail', 'data-signal': r.key});
      tr.appendChild(el('td', {}, withUnit(r.key, r.unit)));
      tr.appendChild(el('td', {}, fmt(r.maxAbsDiff)));
      tr.appendChild(el('td', {}, fmt(r.at)));
      tr.appendChild(el('td', {class: 'result'}, r.pass ? 'pass' : 'fail'));
      tr.addEventListener('click', () => plotCompare(r, a, b));
      table.appendChild(tr);
    });
    plotCompare(res.find(r => !r.pass) || res[0], a, b);
    return res;
  }

  function plotCompare(r, a, b) {
    cmpGraphs.forEach(g => g.destroy());
    const box = document.getElementById('cmp-plots');
    box.textContent = '';
    const mk = title => {
      const div = el('div', {class: 'panel'});
      div.appendChild(el('div', {class: 'panel-title'}, title));
      div.appendChild(el('div', {class: 'graph'}));
      div.appendChild(el('div', {class: 'legend'}));
      box.appendChild(div);
      return div;
    };
    const d1 = mk(withUnit(r.key, r.unit) + ': ' + a + ' and ' + b);
    const d2 = mk('A - B, and the tolerance');
    const sync = {on: false};
    const follow = (g, initial) => {
      if (initial || sync.on || cmpGraphs.length < 2) return;
      sync.on = true;
      const other = cmpGraphs[0] === g ? cmpGraphs[1] : cmpGraphs[0];
      other.updateOptions({dateWindow: g.isZoomed('x') ? g.xAxisRange() : null});
      sync.on = false;
    };
    const g1 = new Dygraph(d1.querySelector('.graph'), mergeRows([byId.get(r.a), byId.get(r.b)]), {
      labels: ['t', 'A: ' + a, 'B: ' + b], labelsDiv: d1.querySelector('.legend'), legend: 'always',
      connectSeparatedPoints: true, xlabel: 't [s]', drawCallback: follow, valueFormatter: v => fmt(v)});
    const g2 = new Dygraph(d2.querySelector('.graph'), r.diff.map(([t, d, tol]) => [t, d, tol, -tol]), {
      labels: ['t', 'A - B', '+tol', '-tol'], labelsDiv: d2.querySelector('.legend'), legend: 'always',
      colors: ['#c00', '#999', '#999'], series: {'+tol': {strokePattern: [4, 3]}, '-tol': {strokePattern: [4, 3]}},
      xlabel: 't [s]', drawCallback: follow, valueFormatter: v => fmt(v)});
    cmpGraphs = [g1, g2];
  }
  document.getElementById('cmp-run').addEventListener('click', renderCompare);

  // ---- study: metrics tables (sortable), tuned parameters, convergence ----
  function sortable(table, header, rows) {
    let by = -1, dir = 1;
    const body = () => {
      while (table.rows.length > 1) table.deleteRow(1);
      const sorted = rows.slice();
      if (by >= 0) {
        sorted.sort((x, y) => {
          const a = parseFloat(x[by]), b = parseFloat(y[by]);
          if (!Number.isNaN(a) && !Number.isNaN(b)) return dir * (a - b);
          return dir * String(x[by]).localeCompare(String(y[by]));
        });
      }
      sorted.forEach(r => {
        const tr = el('tr');
        r.forEach(c => tr.appendChild(el('td', {}, c)));
        table.appendChild(tr);
      });
    };
    const head = el('tr');
    header.forEach((h, i) => {
      const th = el('th', {}, h);
      th.addEventListener('click', () => { dir = by === i ? -dir : 1; by = i; body(); });
      head.appendChild(th);
    });
    table.appendChild(head);
    body();
  }

  const study = document.getElementById('study');
  D.metrics.forEach(m => {
    const block = el('div', {class: 'study-block'});
    block.appendChild(el('h2', {}, 'Metrics: ' + m.file));
    const table = el('table', {class: 'sortable metrics'});
    sortable(table, m.header, m.rows);
    block.appendChild(table);
    study.appendChild(block);
  });
  const studyGraphs = [];
  if (D.tunings.length) {
    const block = el('div', {class: 'study-block'});
    block.appendChild(el('h2', {}, 'Tunings'));
    const list = el('div', {class: 'tunings'});
    block.appendChild(list);
    study.appendChild(block);
    D.tunings.forEach(t => {
      const card = el('div', {class: 'tuning'});
      card.appendChild(el('h3', {}, t.name));
      if (t.params.length) {
        const table = el('table', {class: 'params'});
        t.params.forEach(([k, v]) => { const tr = el('tr'); tr.appendChild(el('td', {}, k)); tr.appendChild(el('td', {}, v)); table.appendChild(tr); });
        card.appendChild(table);
      }
      if (t.convergence) {
        const c = t.convergence, pick = ['best', 'mean'].map(n => c.header.indexOf(n)).filter(i => i >= 0);
        const rows = c.columns[0].map((x, r) => [x].concat(pick.map(i => c.columns[i][r])));
        const positive = rows.every(r => r.slice(1).every(v => v === null || v > 0));
        const g = el('div', {class: 'graph'});
        card.appendChild(g);
        card.appendChild(el('div', {class: 'legend'}));
        studyGraphs.push(() => new Dygraph(g, rows, {labels: [c.header[0]].concat(pick.map(i => c.header[i])), logscale: positive,
          axes: {y: {axisLabelWidth: 64}}, xlabel: c.header[0], ylabel: 'objective', labelsDiv: card.querySelector('.legend'), legend: 'always'}));
      }
      list.appendChild(card);
    });
  }
  const hasStudy = D.metrics.length > 0 || D.tunings.length > 0;
  if (!hasStudy) document.getElementById('study-tab').style.display = 'none';

  // ---- tabs ----
  let studyDrawn = false;
  function view(name) {
    for (const t of document.querySelectorAll('nav .tab')) t.classList.toggle('active', t.dataset.view === name);
    for (const v of document.querySelectorAll('.view')) v.classList.toggle('active', v.id === 'view-' + name);
    // dygraphs measures its div: draw the study's curves once they can be seen
    if (name === 'study' && !studyDrawn) { studyDrawn = true; studyGraphs.forEach(f => f()); }
    if (name === 'compare' && !document.getElementById('cmp-table').rows.length && runNames.length > 1) renderCompare();
  }
  for (const t of document.querySelectorAll('nav .tab')) t.addEventListener('click', () => view(t.dataset.view));

  document.getElementById('title').textContent = D.title;

  // What is shown first: the first scope's first column in each run that has it (up to six runs).
  if (signals.length) {
    const first = signals[0].key;
    signals.filter(s => s.key === first).slice(0, 6).forEach(s => show(s.id, true));
  }

  // The page's programming interface (the browser tests use it; so can a user's console).
  window.inspector = {
    signals: () => signals.map(s => ({id: s.id, run: s.run, scope: s.scope, name: s.name, unit: s.unit})),
    shown: () => [...shown],
    show,
    panels: () => [...panels.entries()].map(([key, p]) => ({key, xRange: p.graph.xAxisRange(), series: p.graph.getLabels().slice(1), points: p.rows.length})),
    windowed: () => signals.filter(s => s.win).map(s => ({id: s.id, rows: s.win.rows, points: s.win.t.length})),
    zoom,
    setCursor: t => setCursor(t, null),
    readout: () => [...document.querySelectorAll('#readout-table tr')].map(r => ({id: r.dataset.signal, text: r.querySelector('.val').textContent})),
    sampleAt: (id, t) => sampleAt(byId.get(id), t),
    compare: (a, b, abs, rel) => compareRuns(a, b, abs, rel).map(r => ({key: r.key, maxAbsDiff: r.maxAbsDiff, at: r.at, pass: r.pass})),
    view,
  };
  // when the first panels were drawn (dygraphs draws in its constructor): the draw time of `make bench`
  window.inspectorReadyMs = performance.now();
})();
