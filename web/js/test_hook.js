// A small read-only view of the page's state for the browser tests (tests/web/): what was received, what the
// 3D scene shows (joint positions read back from the meshes), chart sizes, the preview and the latency record.
// It exposes copies only, so a test cannot change what it checks.
export function installTestHook(parts) {
  const copy = (value) => (value == null ? value : JSON.parse(JSON.stringify(value)));
  const hook = {
    // The newest frame message received and the one drawn (their index), and how many of each.
    frames: () => ({
      received: parts.connection.framesReceived,
      drawn: parts.framesDrawn(),
      lastReceivedIndex: parts.connection.latest?.index ?? null,
      drawnIndex: parts.drawn()?.index ?? null,
    }),
    drawnFrame: () => copy(parts.drawn()),
    // [{id, joints: {name: [x, y, z] world}}] as placed in the scene now.
    scenePeople: () => copy(parts.skeleton?.positions() ?? []),
    // [{id, joints: {name: scale}}]: the spheres' sizes, which follow the joints' confidence.
    sceneScales: () => copy(parts.skeleton?.scales() ?? []),
    chartPoints: () => parts.charts.points(),
    preview: () => ({ channel: parts.preview.channel, loaded: parts.preview.loaded,
                      naturalWidth: parts.preview.img.naturalWidth, src: parts.preview.img.getAttribute('src') }),
    connection: () => parts.connection.state,
    latencies: () => parts.status.latencies.map((s) => s.ms),
    askingForToken: () => parts.asking(),
    hello: () => copy(parts.hello()),
  };
  Object.defineProperty(window, '__smc', { value: Object.freeze(hook), writable: false, configurable: false });
}
