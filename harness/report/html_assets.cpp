#include "harness/report/html_assets.h"

namespace glc {

const char* const kReportCss = R"CSS(
body { font: 14px/1.4 system-ui, sans-serif; margin: 0 24px 48px; color: #1d1d1f; background: #fafafa; }
h1 { font-size: 22px; margin: 16px 0 4px; }
.meta { color: #555; margin-bottom: 12px; }
.banner { padding: 8px 12px; border-radius: 6px; font-weight: 600; margin: 8px 0; }
.banner.ok { background: #e3f6e5; color: #14632a; }
.banner.bad { background: #fde7e7; color: #8a1111; }
.banner.partial { background: #fff4d6; color: #6b4e00; }
table.summary { border-collapse: collapse; margin: 8px 0 16px; background: #fff; }
table.summary th, table.summary td { border: 1px solid #ddd; padding: 4px 8px; text-align: right; }
table.summary th:first-child, table.summary td:first-child, table.summary td.worst { text-align: left; }
.filters { margin: 8px 0 16px; }
.filters button, .row button { font: inherit; padding: 2px 10px; margin-right: 6px; cursor: pointer; }
.row { background: #fff; border: 1px solid #ddd; border-left: 6px solid #999; border-radius: 6px; padding: 10px 14px; margin: 10px 0; }
.row.pass { border-left-color: #2e9e44; }
.row.expected-fail { border-left-color: #8e6bbf; }
.row.unexpected-pass, .row.fail, .row.probe-fail { border-left-color: #d62828; }
.row.timeout, .row.crash { border-left-color: #7a0000; }
.row.not-supported, .row.skip { border-left-color: #bbb; }
.badge { display: inline-block; min-width: 110px; font-weight: 700; text-transform: uppercase; font-size: 12px; }
.row h2 { font-size: 15px; margin: 0 0 4px; }
.row h2 a { color: inherit; }
.pair { color: #333; font-weight: 400; margin-left: 8px; }
.chips span { display: inline-block; background: #eef1f6; border-radius: 10px; padding: 0 8px; margin: 2px 4px 2px 0; font-size: 12px; }
.chips span.tag { background: #e6f0e0; }
.stats { font-family: ui-monospace, monospace; font-size: 12px; white-space: pre-wrap; margin: 6px 0; }
.images { display: flex; gap: 14px; flex-wrap: wrap; align-items: flex-start; }
figure { margin: 0; }
figure img { image-rendering: pixelated; cursor: zoom-in; border: 1px solid #ccc; background: #000; display: block; }
figcaption { font-size: 12px; color: #555; max-width: 280px; }
.missing { width: 256px; height: 128px; border: 1px dashed #c66; color: #a33; font-size: 12px; padding: 6px; box-sizing: border-box; overflow: auto; }
#zoom { position: fixed; inset: 0; background: rgba(0,0,0,.85); display: none; align-items: center; justify-content: center; flex-direction: column; z-index: 10; }
#zoom.open { display: flex; }
#zoom img { image-rendering: pixelated; cursor: zoom-out; }
#zoom .info { color: #eee; font-family: ui-monospace, monospace; margin-top: 8px; }
)CSS";

const char* const kReportScript = R"JS(
(function () {
  'use strict';
  window.addEventListener('error', function (e) {
    document.body.setAttribute('data-report', 'error: ' + e.message);
  });
  var zoom = document.getElementById('zoom');
  var zoomImg = zoom.querySelector('img');
  var zoomInfo = zoom.querySelector('.info');
  var zoomScale = 1;
  // Integer scale only, so every image pixel is exactly scale x scale screen pixels.
  function openZoom(img) {
    var w = img.naturalWidth, h = img.naturalHeight;
    zoomScale = Math.max(1, Math.floor(Math.min((window.innerWidth - 40) / w, (window.innerHeight - 80) / h)));
    zoomImg.src = img.src;
    zoomImg.width = w * zoomScale;
    zoomImg.height = h * zoomScale;
    zoomImg.dataset.h = h;
    zoomInfo.textContent = img.alt + ' - ' + w + 'x' + h + ' at ' + zoomScale + 'x';
    zoom.classList.add('open');
  }
  zoom.addEventListener('click', function () { zoom.classList.remove('open'); });
  zoomImg.addEventListener('mousemove', function (e) {
    var x = Math.floor(e.offsetX / zoomScale);
    var y = Number(zoomImg.dataset.h) - 1 - Math.floor(e.offsetY / zoomScale);
    zoomInfo.textContent = 'pixel (' + x + ', ' + y + ') in GL window coordinates (y up), ' + zoomScale + 'x';
  });
  document.querySelectorAll('figure img').forEach(function (img) {
    img.addEventListener('click', function () { openZoom(img); });
  });
  // Flicker: the actual image's slot alternates between actual and expected twice a second.
  document.querySelectorAll('.row').forEach(function (row) {
    var button = row.querySelector('button.flicker');
    if (!button) return;
    var actual = row.querySelector('img.actual');
    var caption = row.querySelector('figcaption.actual');
    var original = caption.textContent;
    var sources = [actual.getAttribute('src'), button.getAttribute('data-expected')];
    var timer = null, shown = 0;
    button.addEventListener('click', function () {
      if (timer) {
        clearInterval(timer); timer = null; shown = 0;
        actual.src = sources[0]; caption.textContent = original; button.textContent = 'flicker';
        return;
      }
      button.textContent = 'stop flicker';
      timer = setInterval(function () {
        shown = 1 - shown;
        actual.src = sources[shown];
        caption.textContent = shown ? 'showing: EXPECTED' : original;
      }, 500);
    });
  });
  document.querySelectorAll('.filters button').forEach(function (button) {
    button.addEventListener('click', function () {
      var only = button.getAttribute('data-only');
      document.querySelectorAll('.row').forEach(function (row) {
        row.style.display = (only === 'all' || row.classList.contains('failing')) ? '' : 'none';
      });
    });
  });
  // Images that were fetched but did not decode: a wrong path or a corrupt PNG.
  window.addEventListener('load', function () {
    var broken = 0;
    document.querySelectorAll('img').forEach(function (img) {
      if (img.getAttribute('src') && img.complete && img.naturalWidth === 0) broken++;
    });
    document.body.setAttribute('data-broken-images', String(broken));
  });
  document.body.setAttribute('data-report', 'ready');
})();
)JS";

}  // namespace glc
