// unbolt report: the charts and tables of a bench, drawn as SVG from the embedded runs.csv
// (tools/view/ReportPage.cpp writes the data). window.unbolt: ready, errors, planners, cells.
(function () {
  'use strict';
  const api = window.unbolt = { ready: false, errors: [] };
  window.addEventListener('error', (e) => api.errors.push(String(e.message || e)));
  const data = JSON.parse(document.getElementById('unbolt-data').textContent);
  const $ = (id) => document.getElementById(id);
  const SVG = 'http://www.w3.org/2000/svg';
  const PALETTE = ['#1f77b4', '#d62728', '#2ca02c', '#ff7f0e', '#9467bd', '#8c564b', '#e377c2', '#17becf', '#bcbd22', '#7f7f7f'];
  const fmtS = (s) => (s >= 100 ? s.toFixed(0) : s >= 1 ? s.toPrecision(3) : s.toPrecision(2)) + ' s';
  const median = (v) => { const s = [...v].sort((a, b) => a - b), n = s.length; return n ? (n % 2 ? s[(n - 1) / 2] : (s[n / 2 - 1] + s[n / 2]) / 2) : NaN; };
  const quantile = (s, q) => { const p = (s.length - 1) * q, i = Math.floor(p); return i + 1 < s.length ? s[i] + (p - i) * (s[i + 1] - s[i]) : s[i]; };

  // runs.csv -> rows; cells as the bench names them (scenario or scenario@clearance).
  const lines = data.runs_csv.split('\n').filter((l) => l.length);
  const head = lines[0].split(',');
  const rows = lines.slice(1).map((l, i) => {
    const f = l.split(','), r = {};
    head.forEach((h, k) => { r[h] = f[k]; });
    r.cell = data.cells[i];
    r.solved = r.solved === '1';
    ['time_s', 'path_length', 'simplified_length', 'clearance'].forEach((k) => { r[k] = parseFloat(r[k]); });
    r.run = parseInt(r.run, 10);
    return r;
  });
  const planners = [...new Set(rows.map((r) => r.planner))].sort();
  const colour = (p) => PALETTE[planners.indexOf(p) % PALETTE.length];
  const cells = [...new Set(rows.map((r) => r.cell))].sort();
  const byCell = {};
  rows.forEach((r) => { ((byCell[r.cell] = byCell[r.cell] || {})[r.planner] = byCell[r.cell][r.planner] || []).push(r); });
  const limit = (data.bench && data.bench.time_limit) || Math.max(...rows.map((r) => r.time_s));
  const solvedTimes = rows.filter((r) => r.solved && r.time_s > 0).map((r) => r.time_s);
  const tmin = Math.max(Math.min(...solvedTimes, limit) / 2, limit * 1e-7, 1e-6);

  function el(name, attrs, parent) {
    const e = document.createElementNS(SVG, name);
    Object.entries(attrs || {}).forEach(([k, v]) => e.setAttribute(k, v));
    if (parent) parent.appendChild(e);
    return e;
  }
  function text(parent, x, y, s, anchor, extra) {
    const t = el('text', Object.assign({ x, y, 'text-anchor': anchor || 'start' }, extra || {}), parent);
    t.textContent = s;
    return t;
  }
  // A chart frame with a log or linear axis each way; returns the svg and the scales.
  function chart(w, h, xr, yr, xlog, ylog, xlabel, ylabel) {
    const m = { l: 48, r: 10, t: 10, b: 34 };
    const svg = el('svg', { width: w, height: h, class: 'chart', viewBox: `0 0 ${w} ${h}` });
    const map = (v, [a, b], log, lo, hi) => {
      const f = log ? (Math.log10(v) - Math.log10(a)) / (Math.log10(b) - Math.log10(a)) : (v - a) / (b - a);
      return lo + Math.min(Math.max(f, -0.02), 1.02) * (hi - lo);
    };
    const x = (v) => map(v, xr, xlog, m.l, w - m.r), y = (v) => map(v, yr, ylog, h - m.b, m.t);
    const axis = el('g', { class: 'axis' }, svg);
    const ticks = (r, log) => {
      if (!log) return [0, 0.25, 0.5, 0.75, 1].map((f) => r[0] + f * (r[1] - r[0]));
      const out = [];
      const within = (v) => v >= r[0] * 0.999 && v <= r[1] * 1.001;
      const steps = Math.log10(r[1] / r[0]) < 2 ? [1, 2, 5] : [1];  // a short log axis also gets 2 and 5
      for (let e = Math.floor(Math.log10(r[0])); e <= Math.ceil(Math.log10(r[1])); ++e) steps.forEach((m) => { if (within(m * 10 ** e)) out.push(m * 10 ** e); });
      return out;
    };
    const label = (v, log) => log ? (v >= 1 ? String(+v.toPrecision(2)) : v.toExponential(0)) : String(+v.toFixed(2));
    ticks(xr, xlog).forEach((v) => {
      el('line', { x1: x(v), x2: x(v), y1: m.t, y2: h - m.b, class: 'grid' }, axis);
      text(axis, x(v), h - m.b + 13, label(v, xlog), 'middle');
    });
    ticks(yr, ylog).forEach((v) => {
      el('line', { x1: m.l, x2: w - m.r, y1: y(v), y2: y(v), class: 'grid' }, axis);
      text(axis, m.l - 4, y(v) + 4, label(v, ylog), 'end');
    });
    el('rect', { x: m.l, y: m.t, width: w - m.l - m.r, height: h - m.t - m.b, fill: 'none', stroke: '#656d76' }, axis);
    text(axis, (m.l + w - m.r) / 2, h - 4, xlabel, 'middle');
    text(axis, 12, (m.t + h - m.b) / 2, ylabel, 'middle', { transform: `rotate(-90 12 ${(m.t + h - m.b) / 2})` });
    return { svg, x, y, m, w, h };
  }

  // Success rate against time: the share of a planner's runs solved within t.
  function successChart(cell) {
    const c = chart(420, 250, [tmin, limit], [0, 1], true, false, 'time (s, log)', 'solved');
    c.svg.classList.add('success');
    c.svg.dataset.cell = cell;
    planners.forEach((p) => {
      const runs = byCell[cell][p];
      if (!runs) return;
      const times = runs.filter((r) => r.solved).map((r) => Math.max(r.time_s, tmin)).sort((a, b) => a - b);
      let d = `M ${c.x(tmin)} ${c.y(0)}`;
      times.forEach((t, i) => { d += ` H ${c.x(t)} V ${c.y((i + 1) / runs.length)}`; });
      d += ` H ${c.x(limit)}`;
      el('path', { d, fill: 'none', stroke: colour(p), 'stroke-width': 2, class: 'series', 'data-planner': p }, c.svg);
    });
    return c.svg;
  }
  // Box plots of the solved runs' times (log): quartiles, whiskers to the extremes, a dot per run.
  function boxChart(cell) {
    const present = planners.filter((p) => byCell[cell][p]);
    const c = chart(Math.max(220, 70 + 52 * present.length), 250, [0, 1], [tmin, limit], false, true, '', 'time (s, log)');
    c.svg.classList.add('boxes');
    c.svg.dataset.cell = cell;
    c.svg.querySelectorAll('.axis text[text-anchor=middle]').forEach((t) => { if (t.getAttribute('y') > c.h - c.m.b) t.remove(); });
    const band = (c.w - c.m.l - c.m.r) / present.length;
    present.forEach((p, i) => {
      const runs = byCell[cell][p];
      const t = runs.filter((r) => r.solved).map((r) => Math.max(r.time_s, tmin)).sort((a, b) => a - b);
      const cx = c.m.l + band * (i + 0.5), g = el('g', { class: 'box series', 'data-planner': p }, c.svg);
      text(g, cx, c.h - c.m.b + 13, p.length > 9 ? p.slice(0, 9) + '.' : p, 'middle', { fill: colour(p) });
      text(g, cx, c.h - c.m.b + 25, `${t.length}/${runs.length}`, 'middle');
      if (!t.length) return;
      const q1 = quantile(t, 0.25), q2 = quantile(t, 0.5), q3 = quantile(t, 0.75), bw = Math.min(30, band * 0.6);
      el('line', { x1: cx, x2: cx, y1: c.y(t[0]), y2: c.y(t[t.length - 1]), stroke: colour(p) }, g);
      el('rect', { x: cx - bw / 2, width: bw, y: c.y(q3), height: Math.max(c.y(q1) - c.y(q3), 1), fill: colour(p), 'fill-opacity': 0.25, stroke: colour(p) }, g);
      el('line', { x1: cx - bw / 2, x2: cx + bw / 2, y1: c.y(q2), y2: c.y(q2), stroke: colour(p), 'stroke-width': 2 }, g);
      t.forEach((v) => el('circle', { cx: cx + bw * 0.7, cy: c.y(v), r: 1.6, fill: colour(p) }, g));
    });
    return c.svg;
  }
  function legend(parent) {  // the planners' colours; appended to parent when given
    const div = document.createElement('div');
    planners.forEach((p) => {
      const s = document.createElement('span');
      s.style.cssText = `color:${colour(p)};margin-right:12px;font-weight:600`;
      s.textContent = '\u25a0 ' + p;
      div.appendChild(s);
    });
    if (parent) parent.appendChild(div);
    return div;
  }
  function table(headCells, bodyRows) {
    const t = document.createElement('table');
    const tr = t.insertRow();
    headCells.forEach((h) => { const th = document.createElement('th'); th.textContent = h; tr.appendChild(th); });
    bodyRows.forEach((r) => { const row = t.insertRow(); r.forEach((v) => { row.insertCell().textContent = v; }); });
    return t;
  }

  function mediansTable() {
    const ours = planners.includes(data.ours) ? data.ours : null;
    const body = cells.map((cell) => {
      const row = [cell], medians = {};
      planners.forEach((p) => {
        const runs = byCell[cell][p];
        if (!runs) { row.push('-'); return; }
        const t = runs.filter((r) => r.solved).map((r) => r.time_s);
        if (t.length) medians[p] = median(t);
        const m = t.length ? fmtS(medians[p]) : 'none';
        row.push(t.length === runs.length ? m : `${t.length}/${runs.length}, ${m}`);
      });
      if (ours) {
        const others = Object.entries(medians).filter(([p]) => p !== ours).map(([, m]) => m);
        const mine = medians[ours];
        const solved = (byCell[cell][ours] || []).filter((r) => r.solved).map((r) => r.time_s);
        row.push(mine && others.length ? (Math.min(...others) / mine).toPrecision(3) + 'x' : '-');
        row.push(mine ? (Math.max(...solved) / mine).toPrecision(3) : '-');
      }
      return row;
    });
    const headCells = ['scenario', ...planners, ...(ours ? [`x best other (${ours})`, 'tail'] : [])];
    $('medians').appendChild(table(headCells, body));
    if (ours) {
      const p = document.createElement('p');
      p.className = 'note';
      p.textContent = `x best other: the best other planner's median / ${ours}'s (above 1: ${ours} is faster; a planner without a solved run does not count). tail: ${ours}'s slowest solved run / its median.`;
      $('medians').appendChild(p);
    }
  }
  function lengthsTable() {
    const body = cells.map((cell) => [cell, ...planners.map((p) => {
      const s = (byCell[cell][p] || []).filter((r) => r.solved);
      if (!s.length) return '-';
      const raw = median(s.map((r) => r.path_length)), simp = s.filter((r) => isFinite(r.simplified_length)).map((r) => r.simplified_length);
      return simp.length ? `${raw.toPrecision(3)} -> ${median(simp).toPrecision(3)}` : raw.toPrecision(3);
    })]);
    $('lengths').appendChild(table(['scenario (raw -> simplified)', ...planners], body));
  }
  // Median time of the solved runs against the clearance, per planner, for scenarios benched at 2+ clearances.
  function sweeps() {
    const by = {};
    rows.filter((r) => r.clearance > 0).forEach((r) => { ((by[r.scenario] = by[r.scenario] || {})[r.clearance] = 1); });
    const swept = Object.keys(by).filter((s) => Object.keys(by[s]).length >= 2).sort();
    if (!swept.length) { $('sweeps-section').style.display = 'none'; return; }
    $('sweeps-section').insertBefore(legend(), $('sweeps'));
    swept.forEach((s) => {
      const cs = Object.keys(by[s]).map(Number).sort((a, b) => a - b);
      const c = chart(420, 250, [cs[0] / 1.5, cs[cs.length - 1] * 1.5], [tmin, limit], true, true, `clearance of ${s} (mm, log)`, 'median time (s, log)');
      c.svg.classList.add('sweep');
      c.svg.dataset.scenario = s;
      planners.forEach((p) => {
        let d = '';
        cs.forEach((cl) => {
          const runs = rows.filter((r) => r.scenario === s && r.clearance === cl && r.planner === p);
          const t = runs.filter((r) => r.solved).map((r) => r.time_s);
          if (!t.length) return;
          const x = c.x(cl), y = c.y(Math.max(median(t), tmin));
          d += (d ? ' L ' : 'M ') + `${x} ${y}`;
          el('circle', { cx: x, cy: y, r: 3, fill: colour(p) }, c.svg);
          if (t.length < runs.length) text(c.svg, x + 4, y - 4, `${t.length}/${runs.length}`, 'start', { fill: colour(p) });
        });
        if (d) el('path', { d, fill: 'none', stroke: colour(p), 'stroke-width': 2, class: 'series', 'data-planner': p }, c.svg);
      });
      $('sweeps').appendChild(c.svg);
    });
  }
  function cellSections() {
    cells.forEach((cell) => {
      const sec = document.createElement('section');
      const h = document.createElement('h3');
      h.textContent = cell;
      sec.appendChild(h);
      legend(sec);
      const charts = document.createElement('div');
      charts.className = 'charts';
      charts.appendChild(successChart(cell));
      charts.appendChild(boxChart(cell));
      sec.appendChild(charts);
      const runs = document.createElement('div');
      runs.className = 'runs';
      planners.forEach((p) => {
        const rs = byCell[cell][p];
        if (!rs || !rs.some((r) => data.views[`${cell}/${p}/${r.run}`])) return;
        const line = document.createElement('div');
        line.textContent = p + ': ';
        rs.forEach((r) => {
          const href = data.views[`${cell}/${p}/${r.run}`];
          const a = document.createElement(href ? 'a' : 'span');
          if (href) a.href = href;
          a.textContent = 'run ' + r.run;
          if (!r.solved) a.className = 'failed';
          a.title = `${r.status}, ${fmtS(r.time_s)}`;
          line.appendChild(a);
          line.appendChild(document.createTextNode(' '));
        });
        runs.appendChild(line);
      });
      sec.appendChild(runs);
      $('cells').appendChild(sec);
    });
  }

  try {
    $('about').textContent = `${rows.length} runs, ${cells.length} scenarios, ${planners.length} planners, time limit ${fmtS(limit)}` +
      (data.bench && data.bench.started ? `, started ${data.bench.started}` : '') + '. Success rate: share of the runs solved within t (a solved run holds on the original triangles).';
    mediansTable();
    lengthsTable();
    sweeps();
    cellSections();
  } catch (e) {
    api.errors.push(String(e && e.stack || e));
  }
  api.planners = planners;
  api.cells = cells.map((c) => ({ cell: c, planners: planners.filter((p) => byCell[c][p]) }));
  api.ready = true;
  document.body.dataset.ready = '1';
})();
