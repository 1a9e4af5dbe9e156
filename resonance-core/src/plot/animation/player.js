// The player of a resonance animation: one <img> whose source steps through the frames
// (PNG data URIs), with play/pause, step buttons, a time slider, a speed menu and a loop
// switch. No network, no libraries. `root` is the player's <div>, `d` its data:
// frames, times (s), delays (ms at speed 1), repeatDelay (ms), digits, loop.
(function (root, d) {
  "use strict";
  var n = d.frames.length;
  var q = function (c) { return root.querySelector("." + c); };
  var img = q("rp-frame"), slider = q("rp-slider"), play = q("rp-play");
  var time = q("rp-time"), index = q("rp-index"), speed = q("rp-speed");
  var loop = q("rp-loop");
  var i = 0, timer = null, due = 0;
  loop.checked = d.loop;

  function show(k) {
    i = Math.max(0, Math.min(n - 1, k));
    img.src = d.frames[i];
    slider.value = String(i);
    time.textContent = "t = " + d.times[i].toFixed(d.digits) + " s";
    index.textContent = "frame " + (i + 1) + " of " + n;
    root.setAttribute("data-frame", String(i));
  }

  function wait() {
    var ms = d.delays[i] + (i === n - 1 ? d.repeatDelay : 0);
    return ms / parseFloat(speed.value);
  }

  // Each frame is due a fixed time after the one before, so playback keeps time even
  // when a frame is late.
  function tick() {
    timer = null;
    if (i === n - 1) {
      if (!loop.checked) { stop(); return; }
      show(0);
    } else {
      show(i + 1);
    }
    schedule();
  }

  function schedule() {
    due += wait();
    timer = setTimeout(tick, Math.max(0, due - performance.now()));
  }

  function start() {
    if (timer !== null) { return; }
    if (i === n - 1 && !loop.checked) { show(0); }
    play.textContent = "Pause";
    play.setAttribute("aria-pressed", "true");
    due = performance.now();
    schedule();
  }

  function stop() {
    if (timer !== null) { clearTimeout(timer); timer = null; }
    play.textContent = "Play";
    play.setAttribute("aria-pressed", "false");
  }

  function step(k) { stop(); show(k); }

  play.addEventListener("click", function () { if (timer === null) { start(); } else { stop(); } });
  q("rp-first").addEventListener("click", function () { step(0); });
  q("rp-prev").addEventListener("click", function () { step(i - 1); });
  q("rp-next").addEventListener("click", function () { step(i + 1); });
  q("rp-last").addEventListener("click", function () { step(n - 1); });
  slider.addEventListener("input", function () { step(parseInt(slider.value, 10)); });
  speed.addEventListener("change", function () {
    if (timer !== null) { clearTimeout(timer); due = performance.now(); schedule(); }
  });
  root.addEventListener("keydown", function (e) {
    if (e.target === speed) { return; }
    if (e.key === " ") { play.click(); e.preventDefault(); }
    else if (e.key === "ArrowRight") { step(i + 1); e.preventDefault(); }
    else if (e.key === "ArrowLeft") { step(i - 1); e.preventDefault(); }
  });
  show(0);
})
