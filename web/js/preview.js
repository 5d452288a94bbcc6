// The camera preview: an <img> on the server's MJPEG stream (/stream/{channel}.mjpg), the `overlay` channel by
// default, switchable to left, disparity and mask, beside the 3D view or as an inset in its corner. The stream
// is opened again when the connection comes back (a restarted server ends the old one).
import { withToken } from './auth.js';
import { kChannels } from './protocol.js';

const kMaxFps = 15;  // enough to see the athlete; leaves the bandwidth to the frames

export class Preview {
  constructor({ figure, img, select, state, view, side }) {
    this.figure = figure;
    this.img = img;
    this.select = select;
    this.stateText = state;
    this.view = view;
    this.side = side;
    this.channel = 'overlay';
    this.loaded = false;
    this.generation = 0;
    img.addEventListener('load', () => this.setState(true));
    img.addEventListener('error', () => this.setState(false));
    select.addEventListener('change', () => this.setChannel(select.value));
  }

  setState(loaded) {
    this.loaded = loaded;
    this.stateText.textContent = loaded ? '' : 'no image';
  }

  setChannel(channel) {
    if (!kChannels.includes(channel)) return;
    this.channel = channel;
    this.select.value = channel;
    this.open();
  }

  // (Re)opens the stream; the generation makes each URL new so the browser does not reuse a dead one.
  open() {
    this.generation += 1;
    this.loaded = false;
    this.stateText.textContent = 'loading';
    this.img.src = withToken(`/stream/${this.channel}.mjpg?fps=${kMaxFps}&n=${this.generation}`);
  }

  // Stops the stream (e.g. while the server is away: the <img> keeps the last picture).
  close() {
    this.img.removeAttribute('src');
  }

  setInset(inset) {
    this.figure.classList.toggle('inset', inset);
    if (inset) this.view.append(this.figure);
    else this.side.prepend(this.figure);
  }
}
