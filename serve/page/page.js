// The page of `ponder serve`: a run's or a sweep's figures, drawn with
// uPlot from the server's JSON (serve/page_server.h) and redrawn while the
// run or sweep goes on. window.ponderPage holds the charts and what they
// drew (points per chart), for a person's console and the browser tests.
'use strict';

(function () {
  // ?poll_ms=250 refreshes faster (the browser tests' short runs).
  const POLL_MS = Number(new URLSearchParams(location.search).get('poll_ms')) || 1000;
  const CATEGORIES = ['plan', 'act', 'learn', 'messaging', 'waiting', 'other'];
  const CATEGORY_COLORS = ['#0969da', '#1a7f37', '#8250df', '#bf8700',
                           '#cf222e', '#6e7781'];
  const SERIES_COLORS = ['#0969da', '#cf222e', '#1a7f37', '#8250df',
                         '#bf8700', '#1b7c83', '#6e7781'];
  const page = { kind: null, charts: {}, counts: {}, refreshes: 0 };
  window.ponderPage = page;

  const main = document.getElementById('main');

  function el(tag, attrs, children) {
    const node = document.createElement(tag);
    for (const [key, value] of Object.entries(attrs || {})) {
      if (key === 'text') node.textContent = value;
      else if (key === 'style') node.style.cssText = value;
      else node.setAttribute(key, value);
    }
    for (const child of children || []) {
      if (child !== null && child !== undefined) {
        node.append(typeof child === 'string' ? document.createTextNode(child)
                                              : child);
      }
    }
    return node;
  }

  function fmt(value, digits) {
    if (value === null || value === undefined) return '-';
    return Number(value).toFixed(digits === undefined ? 1 : digits);
  }

  async function getJson(url) {
    const response = await fetch(url, { cache: 'no-store' });
    if (!response.ok) throw new Error(url + ': HTTP ' + response.status);
    return response.json();
  }

  function showErrors(extra) {
    const all = window.ponderErrors.concat(extra || []);
    document.getElementById('errors').textContent = all.join('\n');
  }

  function chartWidth() {
    return Math.max(320, Math.min(900, document.body.clientWidth - 48));
  }

  // A section with a title and a body, made once and refilled.
  function section(id, title) {
    let node = document.getElementById(id);
    if (!node) {
      node = el('section', { id: id }, [el('h2', { text: title }),
                                        el('div', { class: 'body' })]);
      main.append(node);
    }
    return node.querySelector('.body');
  }

  // One uPlot chart per name, made at its first data and given new data
  // after; page.counts[name] is how many x values it draws.
  function plot(name, host, makeOptions, data) {
    page.counts[name] = data[0].length;
    let chart = page.charts[name];
    if (chart) {
      chart.setData(data);
      return chart;
    }
    chart = new uPlot(makeOptions(chartWidth()), data, host);
    page.charts[name] = chart;
    return chart;
  }

  function points(color, label) {
    return { label: label, stroke: color, paths: () => null,
             points: { show: true, size: 5, stroke: color, fill: color } };
  }

  function badge(liveness) {
    return el('span', { class: 'badge ' + liveness.replace(' ', '-'),
                        text: liveness });
  }

  // --- a run --------------------------------------------------------------

  function settingsLine(s) {
    if (!s) return 'settings not written yet';
    const parts = [s.env, 'n_mcts ' + s.n_mcts, 'planning ' + s.planning,
                   s.budget_s + ' s ' + s.budget_kind + ' budget' +
                   (s.cost_profile ? ' (' + s.cost_profile + ')' : ''),
                   'seed ' + s.seed, s.actors + ' actor(s)',
                   'schedule ' + s.schedule];
    return parts.join(' \u00b7 ');
  }

  function budgetBar(host, data) {
    const p = data.progress;
    host.replaceChildren();
    if (!p) {
      host.append(el('p', { class: 'note', text: 'no progress.json yet' }));
      return;
    }
    const share = p.budget_s > 0 ? Math.min(1, p.time_s / p.budget_s) : 0;
    host.append(el('div', { class: 'bar' }, [
      el('div', { class: 'spent', style: 'width:' + (100 * share) + '%' }),
      el('div', { class: 'window', style: 'width:15%' }),
      el('div', { class: 'label', text:
        fmt(p.time_s) + ' of ' + fmt(p.budget_s) + ' s (' + p.budget_kind +
        ') \u00b7 ' + p.state + ' \u00b7 ' + p.episodes + ' episodes \u00b7 ' +
        'weights v' + p.weights_version + ' \u00b7 ' + fmt(p.traces_per_s, 0) +
        ' traces/s \u00b7 ' + fmt(p.updates_per_s, 0) + ' updates/s' }),
    ]));
  }

  // What the return chart's hooks draw, as of the newest data (a chart made
  // before the run's settings or summary existed draws them once they do).
  const returnMarks = { budget: null, windowStart: null, finalValue: null };

  function returnChart(host, data) {
    const e = data.episodes;
    const summary = data.summary;
    returnMarks.budget = data.settings ? data.settings.budget_s : null;
    returnMarks.windowStart = data.final_window_start_s;
    returnMarks.finalValue = summary ? summary.final_performance : null;
    const note = host.querySelector('.note') ||
                 host.appendChild(el('p', { class: 'note' }));
    note.textContent = summary && summary.final_performance !== null
      ? 'final performance ' + fmt(summary.final_performance) + ' (line: the mean return of the ' +
        summary.final_window_episodes + ' episodes in the last 15% of the budget, shaded)'
      : 'the last 15% of the budget (shaded) gives the final performance';
    if (!e) return;
    plot('returns', host, (width) => ({
      width: width, height: 300, legend: { live: false },
      scales: { x: { time: false,
                     range: (u, min, max) => [0, returnMarks.budget || max] } },
      axes: [{ label: 'budget time (s)' }, { label: 'return' }],
      series: [{ label: 'time (s)' }, points(SERIES_COLORS[0], 'return')],
      hooks: { drawAxes: [(u) => {
        const { windowStart, finalValue } = returnMarks;
        if (windowStart === null || windowStart === undefined) return;
        const ctx = u.ctx;
        const left = u.valToPos(windowStart, 'x', true);
        const right = u.bbox.left + u.bbox.width;
        ctx.save();
        ctx.fillStyle = 'rgba(212, 167, 44, 0.15)';
        ctx.fillRect(left, u.bbox.top, Math.max(0, right - left), u.bbox.height);
        if (finalValue !== null && finalValue !== undefined) {
          const y = u.valToPos(finalValue, 'y', true);
          ctx.strokeStyle = '#d4a72c';
          ctx.lineWidth = 3;
          ctx.beginPath();
          ctx.moveTo(left, y);
          ctx.lineTo(right, y);
          ctx.stroke();
        }
        ctx.restore();
      }] },
    }), [e.time_s, e['return']]);
  }

  function tracesChart(host, data) {
    const e = data.episodes;
    if (!e) return;
    plot('traces', host, (width) => ({
      width: width, height: 200, legend: { live: false },
      scales: { x: { time: false } },
      axes: [{ label: 'budget time (s)' }, { label: 'traces per step' }],
      series: [{ label: 'time (s)' }, points(SERIES_COLORS[2], 'traces/step')],
    }), [e.time_s, e.traces_per_step]);
  }

  function learnerChart(host, data) {
    const l = data.learner;
    if (!l) return;
    plot('learner', host, (width) => ({
      width: width, height: 220, legend: { live: false },
      scales: { x: { time: false } },
      axes: [{ label: 'budget time (s)' }, { label: 'updates' },
             { label: 'weights version', scale: 'version', side: 1,
               grid: { show: false } }],
      series: [{ label: 'time (s)' },
               { label: 'updates', stroke: SERIES_COLORS[0], width: 2 },
               { label: 'weights version', stroke: SERIES_COLORS[1],
                 scale: 'version', width: 2 }],
    }), [l.time_s, l.updates, l.weights_version]);
  }

  function splitOf(process, kind) {
    return process[kind] || process.wall;
  }

  function timeSplit(host, data) {
    host.replaceChildren();
    // budget.json once the run ended; while it goes on budget_so_far.json,
    // rewritten with progress.json.
    const budget = data.budget || data.budget_so_far;
    if (!budget) {
      host.append(el('p', { class: 'note', text:
        'where every process\'s time went shows once the learner has written its first progress.json' }));
      page.counts.split = 0;
      return;
    }
    const kind = budget.kind;
    const rows = budget.processes.map((process) => {
      const split = splitOf(process, kind);
      const total = CATEGORIES.reduce((sum, c) => sum + (split[c] || 0), 0);
      const bar = el('div', { class: 'split' }, CATEGORIES.map((c, i) =>
        el('div', { title: c + ' ' + fmt(split[c], 2) + ' s',
                    style: 'background:' + CATEGORY_COLORS[i] + ';width:' +
                           (total > 0 ? 100 * (split[c] || 0) / total : 0) + '%' })));
      return el('tr', {}, [el('td', { text: process.name }),
                           el('td', {}, [bar]),
                           ...CATEGORIES.map((c) => el('td', { text: fmt(split[c], 2) })),
                           el('td', { text: fmt(total, 2) })]);
    });
    host.append(el('div', { class: 'legend' }, CATEGORIES.map((c, i) =>
      el('span', {}, [el('i', { style: 'background:' + CATEGORY_COLORS[i] }), c]))));
    host.append(el('table', {}, [
      el('tr', {}, [el('th', { text: 'process (' + kind + ' s)' }), el('th', {}),
                    ...CATEGORIES.map((c) => el('th', { text: c })),
                    el('th', { text: 'total' })]),
      ...rows]));
    host.append(el('p', { class: 'note', text: data.budget
      ? 'the whole run (budget.json)'
      : 'so far, at ' + fmt(budget.elapsed_s) + ' of ' + fmt(budget.budget_s) +
        ' s of budget; each actor as of its last report (budget_so_far.json)' }));
    page.counts.split = rows.length;
  }

  function actorsTable(host, data) {
    host.replaceChildren();
    const p = data.progress;
    const s = data.summary;
    host.append(el('p', { text:
      (p ? p.actors_joined + ' of ' + p.actors_expected + ' actor slot(s) joined' : '') +
      (s ? ' \u00b7 ' + s.departures + ' departure(s) \u00b7 ' + s.bad_messages +
           ' bad message(s) \u00b7 ' + s.refused_connections + ' refused connection(s)' : '') }));
    const actors = data.actors || [];
    host.append(el('table', {}, [
      el('tr', {}, [el('th', { text: 'actor' }), el('th', { text: 'episodes' }),
                    el('th', { text: 'last episode at (s)' })]),
      ...actors.map((a) => el('tr', {}, [el('td', { text: a.name }),
                                         el('td', { text: String(a.episodes) }),
                                         el('td', { text: fmt(a.last_episode_s) })]))]));
  }

  function entropyMap(host, map) {
    host.replaceChildren();
    const n = map.xs.length;
    const m = map.ys.length;
    const scale = 5;
    const canvas = el('canvas', { class: 'entropy', width: n * scale,
                                  height: m * scale });
    const ctx = canvas.getContext('2d');
    const top = Math.log(map.num_actions);
    for (let j = 0; j < m; ++j) {
      for (let i = 0; i < n; ++i) {
        const share = Math.min(1, map.entropy[j * n + i] / top);
        const light = Math.round(255 * share);
        ctx.fillStyle = 'rgb(' + light + ',' + light + ',255)';
        // y (left) upwards.
        ctx.fillRect(i * scale, (m - 1 - j) * scale, scale, scale);
      }
    }
    host.append(canvas, el('p', { class: 'note', text:
      'policy entropy by ball position (x forward, y left, ' + fmt(map.xs[0]) +
      ' to ' + fmt(map.xs[n - 1]) + ' m), dark: sure, white: ln ' +
      map.num_actions + '; ' + map.checkpoint }));
  }

  async function runPage(api, entropyApi, name, parentLink) {
    page.kind = 'run';
    const title = document.getElementById('title');
    const status = document.getElementById('status');
    let entropyOf = null;
    const refresh = async () => {
      const data = await getJson(api);
      title.textContent = 'Run ' + name;
      document.title = 'Ponder: run ' + name;
      status.replaceChildren(badge(data.liveness),
                             el('span', { class: 'settings',
                                          text: ' ' + settingsLine(data.settings) }),
                             parentLink || '');
      budgetBar(section('budget', 'Budget'), data);
      returnChart(section('returns', 'Return per episode'), data);
      tracesChart(section('traces', 'Traces per real step'), data);
      learnerChart(section('learner', 'Updates and weights version'), data);
      timeSplit(section('time', 'Where the time went'), data);
      actorsTable(section('actors', 'Actors'), data);
      const env = data.settings ? String(data.settings.env) : '';
      if (env.startsWith('racecar') && data.checkpoint && data.checkpoint !== entropyOf) {
        entropyOf = data.checkpoint;
        entropyMap(section('entropy', 'Policy entropy'), await getJson(entropyApi));
      }
      page.refreshes += 1;
      document.body.dataset.returnPoints = String(page.counts.returns || 0);
      document.body.dataset.liveness = data.liveness;
      showErrors(data.errors);
      return data.liveness === 'live' || data.liveness === 'not started';
    };
    await poll(refresh);
  }

  // --- a sweep ------------------------------------------------------------

  // "learning_rate=0.01, batch_size=32": a combination of the extra axes.
  function axesText(axes) {
    return Object.entries(axes || {}).map(([name, value]) => name + '=' + value).join(', ');
  }

  // One curve per combination of the extra axes and rule, as the rows come
  // (experiment/sweep_report.h's order); its label names what tells it
  // apart from the others.
  function curvesOf(rows) {
    const curves = [];
    for (const row of rows) {
      const key = JSON.stringify([row.axes, row.planning]);
      let curve = curves.find((c) => c.key === key);
      if (!curve) {
        curve = { key: key, axes: axesText(row.axes), planning: row.planning, rows: [] };
        curves.push(curve);
      }
      curve.rows.push(row);
    }
    const rules = new Set(curves.map((c) => c.planning));
    for (const curve of curves) {
      curve.label = [rules.size > 1 || !curve.axes ? curve.planning : '', curve.axes]
        .filter((part) => part).join(', ');
    }
    return curves;
  }

  function tradeoffChart(host, data) {
    const rows = data.rows;
    host.replaceChildren();
    if (!rows.length) {
      host.append(el('p', { class: 'note', text: 'no run has finished yet' }));
      Object.assign(page.counts, { tradeoff: 0, curves: 0, tradeoff_points: 0, best: 0 });
      return;
    }
    // x: n_mcts, or the realised traces per step of a rule that sets its
    // own (n_mcts 0); error bars of one s.e.
    const xOf = (row) => row.n_mcts > 0 ? row.n_mcts : row.mean_traces_per_step;
    const xs = [...new Set(rows.map(xOf))].filter((x) => x > 0).sort((a, b) => a - b);
    const curves = curvesOf(rows);
    const ys = curves.map(() => xs.map(() => null));
    const errors = curves.map(() => xs.map(() => null));
    // Each combination of the axes' best (what results.md bolds): with one
    // rule, each curve's.
    const bests = [];
    curves.forEach((curve, c) => {
      for (const row of curve.rows) {
        const i = xs.indexOf(xOf(row));
        if (i < 0) continue;
        ys[c][i] = row.mean_final;
        errors[c][i] = row.standard_error;
        if (row.best && row.mean_final !== null) bests.push({ c: c, i: i });
      }
    });
    const color = (c) => SERIES_COLORS[c % SERIES_COLORS.length];
    // The rows may gain curves and n_mcts values: a new chart each time.
    if (page.charts.tradeoff) page.charts.tradeoff.destroy();
    delete page.charts.tradeoff;
    // The y range holds every error bar.
    const ends = rows.filter((row) => row.mean_final !== null).flatMap((row) =>
      [row.mean_final - (row.standard_error || 0), row.mean_final + (row.standard_error || 0)]);
    const low = Math.min(...ends);
    const high = Math.max(...ends);
    // Room for the best marks' rings and labels.
    const pad = 0.1 * (high - low || 1);
    plot('tradeoff', host, (width) => ({
      width: width, height: 320, legend: { live: false },
      scales: { x: { time: false, distr: 3, log: 2 },
                y: ends.length ? { range: () => [low - pad, high + pad] } : {} },
      axes: [{ label: 'n_mcts (traces per real step)' },
             { label: 'final performance' }],
      series: [{ label: 'n_mcts' }, ...curves.map((curve, c) => ({
        label: curve.label, stroke: color(c), width: 2,
        spanGaps: true, points: { show: true, size: 7 } }))],
      hooks: { draw: [(u) => {
        const ctx = u.ctx;
        ctx.save();
        ctx.lineWidth = 1.5;
        curves.forEach((curve, c) => {
          ctx.strokeStyle = color(c);
          xs.forEach((x, i) => {
            const y = ys[c][i];
            const se = errors[c][i];
            if (y === null || se === null) return;
            const px = u.valToPos(x, 'x', true);
            const lo = u.valToPos(y - se, 'y', true);
            const hi = u.valToPos(y + se, 'y', true);
            ctx.beginPath();
            ctx.moveTo(px, lo); ctx.lineTo(px, hi);
            ctx.moveTo(px - 4, lo); ctx.lineTo(px + 4, lo);
            ctx.moveTo(px - 4, hi); ctx.lineTo(px + 4, hi);
            ctx.stroke();
          });
        });
        ctx.font = '12px sans-serif';
        for (const best of bests) {
          const px = u.valToPos(xs[best.i], 'x', true);
          const py = u.valToPos(ys[best.c][best.i], 'y', true);
          ctx.strokeStyle = '#d4a72c';
          ctx.lineWidth = 3;
          ctx.beginPath();
          ctx.arc(px, py, 9, 0, 2 * Math.PI);
          ctx.stroke();
          // Beside the ring, on its left at the plot's right edge.
          const width = ctx.measureText('best').width;
          const right = px + 12 + width <= u.bbox.left + u.bbox.width;
          ctx.fillStyle = color(best.c);
          ctx.fillText('best', right ? px + 12 : px - 12 - width, py - 8);
        }
        ctx.restore();
      }] },
    }), [xs, ...ys]);
    page.counts.curves = curves.length;
    page.counts.tradeoff_points = ys.flat().filter((y) => y !== null).length;
    page.counts.best = bests.length;
  }

  // results.md's table (markdown, from the same function that writes it).
  function resultsTable(host, markdown) {
    host.replaceChildren();
    if (!markdown) return;
    const lines = markdown.trim().split('\n').filter((l) => !/^\|[-| :]+\|$/.test(l));
    const cells = (line) => line.replace(/^\||\|$/g, '').split('|').map((c) => c.trim());
    const header = cells(lines[0]);
    host.append(el('table', {}, [
      el('tr', {}, header.map((h) => el('th', { text: h }))),
      ...lines.slice(1).map((line) => {
        const row = cells(line);
        const best = row.some((c) => c.startsWith('**'));
        return el('tr', best ? { class: 'best' } : {},
                  row.map((c) => el('td', { text: c.replace(/\*\*/g, '') })));
      })]));
  }

  function runsTable(host, data) {
    host.replaceChildren();
    // One column per extra axis: every run has the same.
    const axes = data.runs.length ? Object.keys(data.runs[0].axes || {}) : [];
    host.append(el('table', {}, [
      el('tr', {}, ['run', ...axes, 'rule', 'n_mcts', 'seed', 'state', 'progress',
                    'final performance'].map((h) => el('th', { text: h }))),
      ...data.runs.map((run) => {
        const p = run.progress;
        const progress = p ? fmt(100 * p.time_s / p.budget_s, 0) + '% \u00b7 ' +
                             p.episodes + ' ep.' : run.liveness === 'finished'
                             ? run.episodes + ' ep.' : '';
        const link = run.liveness === 'not started'
          ? el('span', { text: run.name })
          : el('a', { href: '/run/' + run.dir + '/', text: run.name });
        return el('tr', {}, [el('td', {}, [link]),
                             ...axes.map((axis) => el('td', { text: run.axes[axis] })),
                             el('td', { text: run.planning }),
                             el('td', { text: String(run.n_mcts) }),
                             el('td', { text: String(run.seed) }),
                             el('td', {}, [badge(run.liveness)]),
                             el('td', { text: progress }),
                             el('td', { text: fmt(run.final_performance) })]);
      })]));
  }

  async function sweepPage(name) {
    page.kind = 'sweep';
    const title = document.getElementById('title');
    const status = document.getElementById('status');
    const refresh = async () => {
      const data = await getJson('/api/sweep');
      title.textContent = 'Sweep ' + name;
      document.title = 'Ponder: sweep ' + name;
      if (!data.runs) {
        status.textContent = 'no sweep.json yet';
        showErrors(data.errors);
        return true;
      }
      const states = {};
      for (const run of data.runs) states[run.liveness] = (states[run.liveness] || 0) + 1;
      status.textContent = Object.entries(states).map(([s, n]) => n + ' ' + s).join(' \u00b7 ') +
                           ' of ' + data.runs.length + ' runs';
      tradeoffChart(section('tradeoff', 'Final performance against n_mcts (mean \u00b1 s.e. over seeds)'), data);
      resultsTable(section('results', 'results.md'), data.results_table);
      runsTable(section('runs', 'Runs'), data);
      page.refreshes += 1;
      showErrors(data.errors);
      return data.runs.some((run) => run.liveness !== 'finished' && run.liveness !== 'dead');
    };
    await poll(refresh);
  }

  // Refreshes until `refresh` says nothing more will change.
  async function poll(refresh) {
    let goesOn = true;
    while (goesOn) {
      try {
        goesOn = await refresh();
      } catch (error) {
        window.ponderErrors.push(String(error));
        showErrors();
      }
      if (goesOn) await new Promise((done) => setTimeout(done, POLL_MS));
    }
    document.body.dataset.settled = 'true';
  }

  async function start() {
    const path = location.pathname;
    if (path.startsWith('/run/')) {
      const dir = path.slice('/run/'.length).replace(/\/$/, '');
      const back = el('a', { href: '/', text: ' \u2190 the sweep' });
      return runPage('/api/run/' + dir, '/api/entropy/' + dir, decodeURIComponent(dir), back);
    }
    const root = await getJson('/api/root');
    if (root.kind === 'run') return runPage('/api/run', '/api/entropy', root.name, null);
    return sweepPage(root.name);
  }

  start().catch((error) => {
    window.ponderErrors.push(String(error));
    showErrors();
  });
})();
