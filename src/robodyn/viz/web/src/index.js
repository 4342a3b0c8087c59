// Entry point of the bundle (global `RobodynViewer`): start() for a live page connected to
// the server, start_static() for an exported HTML file.
import { base64ToBytes, decodeMessage } from './codec.js';
import { Connection } from './connection.js';
import { Panel } from './panel.js';
import { Viewer } from './viewer.js';

export { Viewer };

function webSocketUrl() {
  const scheme = window.location.protocol === 'https:' ? 'wss:' : 'ws:';
  return `${scheme}//${window.location.host}${window.location.pathname}`;
}

export function start(container, options = {}) {
  const params = new URLSearchParams(window.location.search);
  const reconnectMs = options.reconnectMs !== undefined ? options.reconnectMs
    : Number(params.get('reconnect_ms') ?? 1000);
  const viewer = new Viewer(container);
  const panel = new Panel(viewer, container);
  viewer.panel = panel;
  viewer.connection = new Connection(viewer, options.url || webSocketUrl(), reconnectMs, (s) => panel.setStatus(s));
  return viewer;
}

// Mesh payloads are stored once in the file; a geometry or object names its payload by
// `data_ref` (an index into `blobs`, each the msgpack encoding of the original `data`).
function resolveBlobs(command, blobs) {
  if (command.type !== 'set_object' || !command.object) return;
  const holders = [...(command.object.geometries || []), command.object.object];
  for (const h of holders) {
    if (h && h.data_ref !== undefined) {
      h.data = decodeMessage(blobs[h.data_ref]);
      delete h.data_ref;
    }
  }
}

export function start_static(container, scene) {
  const viewer = new Viewer(container);
  viewer.panel = new Panel(viewer, container);
  const blobs = scene.blobs.map(base64ToBytes);
  for (const text of scene.messages) {
    const command = decodeMessage(base64ToBytes(text));
    resolveBlobs(command, blobs);
    viewer.handleCommand(command);
  }
  return viewer;
}
