"""The explorers' picture and readouts in the browser: one small widget, one message per move.

An explorer renders its figure with Agg in the kernel. Each slider move sends **one** message
to this widget: the new picture as a complete PNG (the ``png`` trait, a binary buffer) together
with the readouts' HTML (``readouts``, one string per readout). The browser side is the small
ES module below, run by anywidget (shipped with the package: no build step, nothing fetched from
the network). It decodes the PNG (as a data URL: decoded by the page itself, about 1 ms) and,
in the first animation frame in which the image is complete (or at its load event, if that comes
first), draws it on its canvas and puts the new readouts in place in the same task, so picture
and numbers change in the same frame. While one picture is being decoded, only the newest of those
that arrive meanwhile is kept, and each is complete, so a picture can be late but never torn.

Why not ipympl's canvas and an ``ipywidgets.HTML`` per readout: ipympl's browser side loads each
picture into an ``Image`` through a blob URL, copies it to a second canvas and encodes that as a
data URL (``toDataURL``) after every picture, and each readout was a message of its own, handled
and laid out separately by the page; on the page's one main thread, next to JupyterLab's own
work, that put 25-30 ms between a picture's arrival and its drawing here.

Layout: the picture (fixed CSS size ``width`` x ``height``) and a readout column of fixed width
(``column_px``) in a row that wraps: beside the picture where the notebook is wide enough, below
it otherwise. Readout i is a ``<div>`` with the CSS classes ``readout_classes[i]``.

The pointer: dragging the picture sends press / move / release events (CSS pixels from the
picture's top-left corner) to the kernel, which hands them to matplotlib as mouse events on the
figure's canvas, so a 3-D axes turns as it does in any matplotlib window. A pointer event is
sent once the previous one has been answered (by the next picture, whatever caused it, or by an
``ack`` message; after 1 s without an answer, anyway), and moves waiting meanwhile collapse into
the newest one, so a drag does not flood a busy kernel.

HiDPI screens: the browser reports ``window.devicePixelRatio`` (``ratio``) when the picture is
shown and whenever it changes (browser zoom, a window moved to another screen), and the
explorer renders at that many pixels per CSS pixel; the picture keeps its CSS size. With two
views of one explorer on screens of different ratios, the last one reported wins.

DOM hooks: the widget's element holds ``.course-picture`` (with one ``<canvas>`` of class
``course-picture-canvas``, whose ``data-pictures`` attribute counts the pictures drawn) and
``.course-readouts`` (the readouts).
"""

_ESM = r"""
function render({ model, el }) {
  const row = document.createElement("div");
  row.style.cssText = "display:flex;flex-flow:row wrap;align-items:flex-start";
  const frame = document.createElement("div");
  frame.className = "course-picture";
  frame.style.flex = "0 0 auto";
  const canvas = document.createElement("canvas");
  canvas.className = "course-picture-canvas";
  canvas.style.cssText = "display:block;touch-action:none;cursor:grab";
  frame.appendChild(canvas);
  const column = document.createElement("div");
  column.className = "course-readouts";
  column.style.cssText = "box-sizing:border-box;padding:0 0 0 12px;flex:0 0 auto;"
    + "font-size:var(--jp-widgets-font-size,13px);line-height:1.4;"
    + "color:var(--jp-widgets-label-color,var(--jp-ui-font-color1,#000))";
  const slots = model.get("readout_classes").map((classes) => {
    const div = document.createElement("div");
    div.className = classes;
    div.style.margin = "2px 0";
    column.appendChild(div);
    return div;
  });
  row.append(frame, column);
  el.appendChild(row);
  const ctx = canvas.getContext("2d");
  let alive = true;

  function fit() {
    const w = model.get("width"), h = model.get("height");
    for (const node of [frame, canvas]) {
      node.style.width = w + "px";
      node.style.height = h + "px";
    }
    const c = model.get("column_px") + "px";
    column.style.width = c;
    column.style.minWidth = c;
  }
  function showReadouts() {
    model.get("readouts").forEach((html, i) => {
      const div = slots[i];
      if (div && div.__html !== html) {
        div.innerHTML = html;
        div.__html = html;
      }
    });
  }

  // A PNG's bytes as an image, through a data URL: decoded by the page itself, 1 ms here for an
  // explorer's picture, against 4 ms (idle) to 20 ms (busy page) through a blob URL or
  // createImageBitmap, which read the bytes back through the browser's blob storage. The image
  // is ready (complete) soon after its source is set, but its load event is a task of its own
  // that the page's other work (the kernel's next messages, a frame) can hold back by 5-15 ms:
  // so it is also looked at in each animation frame, and drawn in the first one where it is
  // complete, before that frame is painted; whichever comes first, the frame or the event.
  function load(data) {
    const bytes = ArrayBuffer.isView(data)
      ? new Uint8Array(data.buffer, data.byteOffset, data.byteLength)
      : new Uint8Array(data);
    let text = "";
    for (let i = 0; i < bytes.length; i += 0x8000) {
      text += String.fromCharCode.apply(null, bytes.subarray(i, i + 0x8000));
    }
    return new Promise((resolve) => {
      const image = new Image();
      let settled = false;
      const settle = (result) => {
        if (!settled) {
          settled = true;
          resolve(result);
        }
      };
      image.onload = () => settle(image);
      image.onerror = () => {
        console.error("course_lib picture: cannot decode a picture");
        settle(null);
      };
      image.src = "data:image/png;base64," + btoa(text);
      const check = () => {
        if (settled || !alive) return;
        if (image.complete && image.naturalWidth > 0) settle(image);
        else requestAnimationFrame(check);
      };
      requestAnimationFrame(check);
    });
  }

  // The newest picture not yet drawn; one decode at a time. New readouts that came with a
  // picture are shown when it is drawn, in the same task.
  let wanted = null, decoding = false, drawn = 0, readoutsWaiting = false;
  async function paint() {
    if (decoding) return;
    decoding = true;
    try {
      while (wanted !== null && alive) {
        const data = wanted;
        wanted = null;
        const image = await load(data);
        if (image !== null && alive) {
          if (canvas.width !== image.naturalWidth) canvas.width = image.naturalWidth;
          if (canvas.height !== image.naturalHeight) canvas.height = image.naturalHeight;
          ctx.clearRect(0, 0, canvas.width, canvas.height);
          ctx.drawImage(image, 0, 0);
          canvas.dataset.pictures = String(++drawn);
        }
        if (wanted === null && readoutsWaiting) {
          readoutsWaiting = false;
          showReadouts();
        }
      }
    } finally {
      decoding = false;
    }
  }
  // One kernel message may change the picture, the readouts or both: look once all its
  // changes are in (a microtask later).
  let pngChanged = false, readoutsChanged = false, looking = false;
  function look() {
    looking = false;
    if (pngChanged) {
      const data = model.get("png");
      if (data && data.byteLength) wanted = data;
    }
    if (readoutsChanged) {
      if (wanted !== null || decoding) readoutsWaiting = true;
      else showReadouts();
    }
    pngChanged = readoutsChanged = false;
    if (wanted !== null) paint();
  }
  function changed(which) {
    if (which === "png") { pngChanged = true; answered(); }
    else readoutsChanged = true;
    if (!looking) { looking = true; queueMicrotask(look); }
  }
  const onPng = () => changed("png");
  const onReadouts = () => changed("readouts");

  // Pointer events to the kernel: one in flight; waiting moves collapse into the newest.
  const queue = [];
  let inflight = false, timer = null;
  function flush() {
    if (inflight || queue.length === 0 || !alive) return;
    inflight = true;
    clearTimeout(timer);
    timer = setTimeout(answered, 1000); // a lost answer must not stop the drag
    try {
      model.send(queue.shift());
    } catch (err) {
      console.error("course_lib picture: cannot send a pointer event", err);
    }
  }
  function answered() {
    inflight = false;
    clearTimeout(timer);
    flush();
  }
  function post(kind, e) {
    const r = canvas.getBoundingClientRect();
    const m = { kind, x: e.clientX - r.left, y: e.clientY - r.top };
    const last = queue[queue.length - 1];
    if (kind === "move" && last && last.kind === "move") queue[queue.length - 1] = m;
    else queue.push(m);
    flush();
  }
  canvas.addEventListener("pointerdown", (e) => {
    if (e.button !== 0) return;
    canvas.setPointerCapture(e.pointerId);
    canvas.style.cursor = "grabbing";
    e.preventDefault();
    post("press", e);
  });
  canvas.addEventListener("pointermove", (e) => {
    if (canvas.hasPointerCapture(e.pointerId)) post("move", e);
  });
  const release = (e) => {
    if (!canvas.hasPointerCapture(e.pointerId)) return;
    canvas.releasePointerCapture(e.pointerId);
    canvas.style.cursor = "grab";
    post("release", e);
  };
  canvas.addEventListener("pointerup", release);
  canvas.addEventListener("pointercancel", release);
  const onMessage = (m) => { if (m && m.ack) answered(); };

  const handlers = [
    ["change:png", onPng],
    ["change:readouts", onReadouts],
    ["change:width", fit],
    ["change:height", fit],
    ["change:column_px", fit],
    ["msg:custom", onMessage],
  ];
  for (const [name, handler] of handlers) model.on(name, handler);
  fit();
  showReadouts();
  pngChanged = true;
  look();
  // The device pixel ratio now, and again whenever it changes (browser zoom, another screen).
  let ratioQuery = null;
  function reportRatio() {
    const ratio = window.devicePixelRatio || 1;
    if (Math.abs(model.get("ratio") - ratio) > 1e-9) {
      model.set("ratio", ratio);
      model.save_changes();
    }
    if (ratioQuery) ratioQuery.removeEventListener("change", reportRatio);
    ratioQuery = window.matchMedia ? window.matchMedia(`(resolution: ${ratio}dppx)`) : null;
    if (ratioQuery) ratioQuery.addEventListener("change", reportRatio);
  }
  reportRatio();
  return () => {
    alive = false;
    clearTimeout(timer);
    for (const [name, handler] of handlers) model.off(name, handler);
    if (ratioQuery) ratioQuery.removeEventListener("change", reportRatio);
  };
}
export default { render };
"""

_PICTURE = None

_EVENTS = {
    "press": "button_press_event",
    "move": "motion_notify_event",
    "release": "button_release_event",
}


def picture_class():
    """The picture widget class (built on first use: ``import course_lib`` stays light)."""
    global _PICTURE
    if _PICTURE is not None:
        return _PICTURE
    import anywidget
    import traitlets

    class Picture(anywidget.AnyWidget):
        """The picture (``png``) and the readouts (``readouts``) in the browser; see the
        module notes.

        ``on_pointer(kind, x, y)`` is called for each pointer event (kind "press", "move" or
        "release", x and y in CSS pixels from the top-left corner); it returns True if it sent
        a new picture, else the browser is told that the event was handled.
        """

        _esm = _ESM
        png = traitlets.Bytes(b"").tag(sync=True)
        width = traitlets.Int(0).tag(sync=True)
        height = traitlets.Int(0).tag(sync=True)
        column_px = traitlets.Int(0).tag(sync=True)
        readout_classes = traitlets.List(traitlets.Unicode()).tag(sync=True)
        readouts = traitlets.List(traitlets.Unicode()).tag(sync=True)
        # set by the browser: its device pixel ratio (no echo back to the window that sent it)
        ratio = traitlets.Float(1.0).tag(sync=True, echo_update=False)

        def __init__(self, on_pointer=None, **kwargs):
            super().__init__(**kwargs)
            self.on_pointer = on_pointer
            self.on_msg(self._on_custom_msg)

        def _on_custom_msg(self, _widget, content, _buffers):
            kind = content.get("kind") if isinstance(content, dict) else None
            sent = False
            try:
                if kind in _EVENTS and self.on_pointer is not None:
                    x, y = _finite(content.get("x")), _finite(content.get("y"))
                    if x is not None and y is not None:
                        sent = self.on_pointer(kind, x, y)
            finally:
                if not sent:
                    self.send({"ack": True})

    _PICTURE = Picture
    return Picture


def _finite(value):
    """A coordinate from the browser as a finite float, else None (the event is ignored)."""
    try:
        value = float(value)
    except (TypeError, ValueError):
        return None
    return value if value == value and abs(value) < 1e6 else None


def mouse_event(figure, kind, x, y, css_width):
    """Hand a pointer event (CSS pixels from the top-left corner of a picture ``css_width``
    wide) to matplotlib as a mouse event on ``figure``'s canvas (left button)."""
    from matplotlib.backend_bases import MouseButton, MouseEvent

    name = _EVENTS[kind]
    canvas = figure.canvas
    scale = figure.bbox.width / float(css_width)
    button = None if kind == "move" else MouseButton.LEFT
    event = MouseEvent(name, canvas, x * scale, figure.bbox.height - y * scale, button=button)
    canvas.callbacks.process(name, event)
