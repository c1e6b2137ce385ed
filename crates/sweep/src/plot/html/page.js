// phase-diagram.html: tooltips, selection, filters. Reads the point data as JSON text only and
// writes it with textContent, so nothing from the results is parsed as HTML.
(function () {
  'use strict';
  var data = JSON.parse(document.getElementById('vesphase-data').textContent);
  var map = document.getElementById('map');
  var tip = document.getElementById('tip');
  var detail = document.getElementById('detail');
  var marks = {};
  Array.prototype.forEach.call(document.querySelectorAll('#points .pt'), function (g) {
    marks[g.getAttribute('data-i')] = g;
  });
  var rows = Array.prototype.slice.call(document.querySelectorAll('#point-list tbody tr'));
  var selected = null;

  function fields(p) {
    var dl = document.createElement('dl');
    dl.className = 'fields';
    p.rows.forEach(function (r) {
      var dt = document.createElement('dt');
      dt.textContent = r[1];
      var dd = document.createElement('dd');
      dd.textContent = r[2];
      dd.setAttribute('data-field', r[0]);
      dl.appendChild(dt);
      dl.appendChild(dd);
    });
    return dl;
  }
  function head(p) {
    var h = document.createElement('div');
    h.className = 'tip-head';
    h.textContent = p.title;
    return h;
  }
  function showTip(i) {
    var p = data[i], g = marks[i];
    if (!p || !g) { return; }
    tip.textContent = '';
    tip.appendChild(head(p));
    tip.appendChild(fields(p));
    tip.setAttribute('data-i', String(i));
    tip.hidden = false;
    var r = g.getBoundingClientRect(), b = map.getBoundingClientRect();
    var x = r.right - b.left + 10, y = r.top - b.top - 10;
    if (x + tip.offsetWidth > b.width) { x = r.left - b.left - 10 - tip.offsetWidth; }
    if (y + tip.offsetHeight > b.height) { y = Math.max(0, b.height - tip.offsetHeight); }
    tip.style.left = Math.max(0, x) + 'px';
    tip.style.top = Math.max(0, y) + 'px';
  }
  function hideTip() { tip.hidden = true; tip.removeAttribute('data-i'); }
  function link(href, text) {
    var a = document.createElement('a');
    a.href = href;
    a.textContent = text;
    return a;
  }
  function select(i) {
    var p = data[i];
    if (!p) { return; }
    selected = i;
    Object.keys(marks).forEach(function (k) {
      marks[k].classList.toggle('selected', String(k) === String(i));
    });
    rows.forEach(function (tr) {
      tr.classList.toggle('selected', tr.getAttribute('data-i') === String(i));
    });
    detail.textContent = '';
    detail.setAttribute('data-key', p.key);
    var h = document.createElement('h2');
    h.textContent = p.title;
    detail.appendChild(h);
    var links = document.createElement('div');
    links.className = 'links';
    if (p.figure) { links.appendChild(link(p.figure, 'trajectory.svg')); }
    if (p.summary) { links.appendChild(link(p.summary, 'summary.json')); }
    links.appendChild(link(p.folder, p.folder));
    detail.appendChild(links);
    detail.appendChild(fields(p));
    if (p.figure) {
      var img = document.createElement('img');
      img.id = 'figure';
      img.alt = 'trajectory figure of ' + p.title;
      img.src = p.figure;
      detail.appendChild(img);
    } else {
      var none = document.createElement('p');
      none.className = 'hint';
      none.id = 'no-figure';
      none.textContent = 'No trajectory stored for this point.';
      detail.appendChild(none);
    }
  }

  Object.keys(marks).forEach(function (i) {
    var g = marks[i];
    g.addEventListener('mouseenter', function () { showTip(i); });
    g.addEventListener('mouseleave', hideTip);
    g.addEventListener('focus', function () { showTip(i); });
    g.addEventListener('blur', hideTip);
    g.addEventListener('click', function () { select(i); });
    g.addEventListener('keydown', function (e) {
      if (e.key === 'Enter' || e.key === ' ') { e.preventDefault(); select(i); }
    });
  });
  rows.forEach(function (tr) {
    tr.addEventListener('click', function (e) {
      if (e.target.tagName !== 'A') { select(tr.getAttribute('data-i')); }
    });
  });

  var fm = document.getElementById('f-migration');
  var fd = document.getElementById('f-dynamics');
  var ff = document.getElementById('f-hide-failed');
  var fb = document.getElementById('f-boundary');
  var shown = document.getElementById('shown');
  function apply() {
    var n = 0;
    data.forEach(function (p, i) {
      var show = (!fm.value || p.migration === fm.value) &&
        (!fd.value || p.dynamics === fd.value) &&
        !(ff.checked && p.status === 'failed');
      if (marks[i]) { marks[i].classList.toggle('hidden', !show); }
      if (rows[i]) { rows[i].hidden = !show; }
      if (show) { n += 1; }
    });
    shown.textContent = n + ' of ' + data.length + ' points shown';
    if (fb) { document.getElementById('boundary').classList.toggle('off', !fb.checked); }
    hideTip();
  }
  [fm, fd, ff, fb].forEach(function (el) { if (el) { el.addEventListener('change', apply); } });
  apply();

  // #<key> in the address selects that point.
  var want = decodeURIComponent(location.hash.slice(1));
  data.forEach(function (p, i) { if (want && p.key === want) { select(i); } });
  window.vesphasePageReady = true;
}());
