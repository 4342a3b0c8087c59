// The WebSocket to the server, with automatic reconnect. On a reconnect the viewer resets
// its scene before the server's replay arrives (onopen runs before any onmessage).
export class Connection {
  constructor(viewer, url, reconnectMs, onStatus) {
    this.viewer = viewer;
    this.url = url;
    this.reconnectMs = reconnectMs;
    this.onStatus = onStatus || (() => {});
    this.everOpened = false;
    this.socket = null;
    this.connect();
  }

  connect() {
    this.onStatus('connecting');
    const socket = new WebSocket(this.url);
    socket.binaryType = 'arraybuffer';
    socket.onopen = () => {
      if (this.everOpened) this.viewer.reset();
      this.everOpened = true;
      this.onStatus('connected');
    };
    socket.onmessage = (event) => {
      if (typeof event.data === 'string') {
        console.warn('robodyn viewer: ignoring a text frame (commands are binary msgpack)');
        return;
      }
      this.viewer.handleBytes(new Uint8Array(event.data));
    };
    socket.onclose = () => {
      this.socket = null;
      if (this.reconnectMs > 0) {
        this.onStatus('reconnecting');
        setTimeout(() => this.connect(), this.reconnectMs);
      } else {
        this.onStatus('disconnected');
      }
    };
    this.socket = socket;
  }

  send(bytes) {
    if (this.socket && this.socket.readyState === WebSocket.OPEN) this.socket.send(bytes);
  }

  sendText(text) {
    if (this.socket && this.socket.readyState === WebSocket.OPEN) this.socket.send(text);
  }
}
