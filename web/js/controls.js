// The controls panel (lil-gui): what the coach changes while watching. View settings stay in the page (preview
// channel and layout, trail length, bounding box; follow and the preset views sit on the 3D view itself); the
// model level and the pipeline fields that matter while coaching go to the server with PATCH /api/v1/config.
// The server is the judge: a refused value shows the server's message and the panel returns to the
// configuration in force.
import GUI from 'lil-gui';
import { ApiError, api } from './api.js';
import { kChannels } from './protocol.js';

// The report's five levels by what each adds; a server with more levels (hello.bones) gets them by number.
const kLevelNames = { 1: '1 waist', 2: '2 head', 3: '3 neck', 4: '4 hips', 5: '5 feet' };
const levelOptions = (levels) => Object.fromEntries([['auto', 0],
  ...levels.map((level) => [kLevelNames[level] ?? `level ${level}`, level])]);  // not '6': integer keys sort first

// [section, field, label, options]: only those the server's configuration has are shown.
const kConfigFields = [
  ['stereo', 'matcher', 'stereo matcher', ['bm', 'sgbm']],
  ['stereo', 'num_disparities', 'disparities (px)'],
  ['stereo', 'block_size', 'SAD block (px)'],
  ['segment', 'difference_threshold', 'motion threshold'],
  ['segment', 'depth_band_m', 'depth band (m)'],
  ['segment', 'remove_floor', 'remove floor'],
  ['pose', 'neck_ratio', 'neck ratio'],
  ['direction', 'stationary_speed_mps', 'still below (m/s)'],
  ['metrics', 'speed_window_frames', 'speed window (frames)'],
];

export class Controls {
  // view: {preview, trail, skeleton, stage}; error: the element that shows refused values.
  constructor(container, error, view) {
    this.error = error;
    this.gui = new GUI({ container, title: 'Controls' });
    this.settings = {
      channel: 'overlay', inset: false, trail_s: 10, box: true, model_level: 0,
    };
    this.config = null;
    this.configValues = {};
    this.configControllers = [];
    this.addViewControls(view);
    const model = this.gui.addFolder('Model');
    this.levelController = model.add(this.settings, 'model_level', levelOptions([1, 2, 3, 4, 5])).name('model level')
      .onChange((level) => this.patch({ pose: { model_level: level } }));
    this.pipeline = this.gui.addFolder('Pipeline');
  }

  addViewControls({ preview, trail, skeleton, stage }) {
    const folder = this.gui.addFolder('View');
    this.channelController = folder.add(this.settings, 'channel', kChannels).name('preview')
      .onChange((channel) => preview.setChannel(channel));
    preview.select.addEventListener('change', () => {
      this.settings.channel = preview.channel;
      this.channelController.updateDisplay();
    });
    folder.add(this.settings, 'inset').name('preview as inset').onChange((inset) => preview.setInset(inset));
    folder.add(this.settings, 'trail_s', 0, 30, 1).name('trail (s)').onChange((s) => trail.setLength(s));
    folder.add(this.settings, 'box').name('3D box').onChange((show) => {
      skeleton.setShowBox(show);
      stage.dirty = true;
    });
  }

  // The model levels the server builds (the keys of hello.bones).
  setLevels(levels) {
    const numbers = levels.map(Number).filter((n) => n > 0).sort((a, b) => a - b);
    this.levelController.options(levelOptions(numbers));  // in place: the name and onChange stay
  }

  showError(message) {
    this.error.textContent = message;
    this.error.hidden = !message;
  }

  // The configuration in force (GET /config): fills the pipeline folder the first time, then updates it.
  setConfig(config) {
    this.config = config;
    this.settings.model_level = config.pose?.model_level ?? 0;
    this.levelController.updateDisplay();
    if (!this.configControllers.length) this.buildPipeline(config);
    for (const [section, field] of kConfigFields) {
      if (config[section]?.[field] !== undefined) this.configValues[`${section}.${field}`] = config[section][field];
    }
    for (const controller of this.configControllers) controller.updateDisplay();
  }

  buildPipeline(config) {
    for (const [section, field, label, options] of kConfigFields) {
      const value = config[section]?.[field];
      if (value === undefined) continue;
      const key = `${section}.${field}`;
      this.configValues[key] = value;
      const controller = options ? this.pipeline.add(this.configValues, key, options)
                                 : this.pipeline.add(this.configValues, key);
      controller.name(label).onFinishChange((v) => this.patch({ [section]: { [field]: v } }));
      controller.domElement.title = key;
      controller.domElement.dataset.key = key;
      this.configControllers.push(controller);
    }
  }

  async patch(change) {
    this.showError('');
    try {
      this.setConfig(await api.patchConfig(change));
    } catch (error) {
      this.showError(error instanceof ApiError ? error.message : `the server did not answer: ${error.message}`);
      if (this.config) this.setConfig(this.config);  // back to what is in force
    }
  }

  async load() {
    try {
      this.setConfig(await api.config());
    } catch (error) {
      if (error instanceof ApiError) this.showError(error.message);
    }
  }
}
