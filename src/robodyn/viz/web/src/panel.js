// A small control panel: connection status, the scene tree with show/hide boxes, and
// animation play/pause, reset and a time scrubber.
const STYLE = `
.robodyn-panel { position: absolute; top: 8px; right: 8px; width: 240px; max-height: calc(100% - 16px);
  overflow: auto; background: rgba(20, 22, 28, 0.82); color: #eee; font: 12px/1.4 sans-serif;
  border-radius: 6px; padding: 6px 8px; user-select: none; }
.robodyn-panel h3 { margin: 6px 0 3px; font-size: 12px; font-weight: 600; cursor: pointer; }
.robodyn-panel ul { list-style: none; margin: 0; padding-left: 12px; }
.robodyn-panel > div > ul { padding-left: 0; }
.robodyn-panel label { white-space: nowrap; }
.robodyn-panel summary { cursor: pointer; }
.robodyn-panel li { margin: 1px 0; }
.robodyn-panel button { font-size: 11px; margin-right: 4px; }
.robodyn-panel input[type=range] { width: 100%; }
.robodyn-status-connected { color: #8f8; } .robodyn-status-reconnecting, .robodyn-status-connecting { color: #fc6; }
.robodyn-status-disconnected { color: #f88; }
`;

function el(tag, attrs = {}, ...children) {
  const e = document.createElement(tag);
  Object.assign(e, attrs);
  for (const c of children) e.append(c);
  return e;
}

export class Panel {
  constructor(viewer, container) {
    this.viewer = viewer;
    if (!document.getElementById('robodyn-panel-style')) {
      document.head.append(el('style', { id: 'robodyn-panel-style', textContent: STYLE }));
    }
    container.style.position = container.style.position || 'relative';
    this.status = el('span', { textContent: 'static' });
    this.treeBox = el('div');
    this.playButton = el('button', { textContent: 'play', onclick: () => viewer.playAnimation(!viewer.animationPlaying) });
    this.resetButton = el('button', { textContent: 'reset', onclick: () => viewer.seekAnimation(0) });
    this.timeLabel = el('span', { textContent: '' });
    this.scrub = el('input', { type: 'range', min: 0, max: 1, step: 0.001, value: 0 });
    this.scrub.addEventListener('input', () => {
      viewer.playAnimation(false);
      viewer.seekAnimation(Number(this.scrub.value) * viewer.animationDuration());
    });
    this.animationBox = el('div', {}, this.playButton, this.resetButton, this.timeLabel, this.scrub);
    this.controlsBox = el('div');
    this.controlsTitle = el('h3', { textContent: 'Controls' });
    this.root = el('div', { className: 'robodyn-panel' },
      el('div', {}, 'robodyn viewer · ', this.status),
      el('h3', { textContent: 'Scene' }), this.treeBox,
      this.controlsTitle, this.controlsBox,
      el('h3', { textContent: 'Animation' }), this.animationBox);
    container.append(this.root);
    this.treeTimer = null;
    this.openState = new Map();  // path → folded or not, kept across rebuilds
    viewer.on('tree', () => this.scheduleTree());
    viewer.on('animation', () => this.updateAnimation());
    viewer.on('controls', () => this.updateControls());
    this.sliders = new Map();  // name → {input, label}
    this.updateControls();
    this.scheduleTree();
    this.updateAnimation();
  }

  setStatus(status) {
    this.status.textContent = status;
    this.status.className = `robodyn-status-${status}`;
  }

  // Rebuilding the list costs time proportional to the scene: at most 5 times a second, and
  // spending at most ~5% of the time on it while a big scene streams in.
  scheduleTree() {
    if (this.treeTimer) return;
    const delay = Math.max(200, 20 * (this.rebuildMs || 0));
    this.treeTimer = setTimeout(() => {
      this.treeTimer = null;
      const t0 = performance.now();
      this.rebuildTree();
      this.rebuildMs = performance.now() - t0;
    }, delay);
  }

  rebuildTree() {
    // Nodes with children fold (<details>); the top level starts open, except the viewer's
    // own furniture, and the user's choices are kept across rebuilds.
    const folded = new Set(['Lights', 'Cameras', 'Background']);
    const list = (node, depth) => {
      const ul = el('ul');
      for (const child of node.children.values()) {
        if (child.name === '<object>') continue;
        const box = el('input', { type: 'checkbox', checked: child.object.visible });
        box.addEventListener('change', () => { child.object.visible = box.checked; this.viewer.dirty = true; });
        box.addEventListener('click', (e) => e.stopPropagation());
        const label = el('label', {}, box, ` ${child.name}`);
        const hasChildren = [...child.children.keys()].some((k) => k !== '<object>');
        if (hasChildren) {
          const key = child.path();
          const open = this.openState.has(key) ? this.openState.get(key)
            : depth === 0 && !folded.has(child.name);  // top level open, deeper folded
          const details = el('details', { open }, el('summary', {}, label), list(child, depth + 1));
          details.addEventListener('toggle', () => this.openState.set(key, details.open));
          ul.append(el('li', {}, details));
        } else {
          ul.append(el('li', {}, label));
        }
      }
      return ul;
    };
    this.treeBox.replaceChildren(list(this.viewer.tree.root, 0));
  }

  // Rebuilt when the set of controls changes; values update in place (a slider being
  // dragged keeps its element).
  updateControls() {
    const v = this.viewer;
    const names = [...v.panelControls.keys()].join('\n');
    if (names !== this.controlNames) {
      this.controlNames = names;
      this.sliders.clear();
      const rows = [];
      for (const c of v.panelControls.values()) {
        if (c.slider) {
          const input = el('input', { type: 'range', min: c.min, max: c.max, step: c.step, value: c.value });
          input.dataset.control = c.name;
          const label = el('span', { textContent: ` ${Number(c.value).toFixed(3)}` });
          input.addEventListener('input', () => {
            label.textContent = ` ${Number(input.value).toFixed(3)}`;
            v.moveSlider(c.name, Number(input.value));
          });
          this.sliders.set(c.name, { input, label });
          rows.push(el('div', {}, el('div', {}, c.name, label), input));
        } else {
          const button = el('button', { textContent: c.name, onclick: () => v.clickButton(c.name) });
          button.dataset.control = c.name;
          rows.push(el('div', {}, button));
        }
      }
      this.controlsBox.replaceChildren(...rows);
    }
    for (const [name, s] of this.sliders) {
      const c = v.panelControls.get(name);
      if (c && document.activeElement !== s.input) {
        s.input.value = String(c.value);
        s.label.textContent = ` ${Number(c.value).toFixed(3)}`;
      }
    }
    const any = v.panelControls.size > 0;
    this.controlsTitle.style.display = any ? '' : 'none';
    this.controlsBox.style.display = any ? '' : 'none';
  }

  updateAnimation() {
    const v = this.viewer;
    const duration = v.animationDuration();
    this.animationBox.style.display = duration > 0 ? '' : 'none';
    this.playButton.textContent = v.animationPlaying ? 'pause' : 'play';
    const t = v.animationTime();
    this.timeLabel.textContent = `${t.toFixed(2)} / ${duration.toFixed(2)} s`;
    if (duration > 0 && document.activeElement !== this.scrub) this.scrub.value = String(Math.min(1, t / duration));
  }
}
