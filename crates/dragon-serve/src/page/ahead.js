// Playing from memory: the formations of the next moments are fetched in blocks, ahead of
// the clock, one per display frame, so that each animation frame draws a formation already
// at hand instead of waiting a round trip to the server for it. Every frame drawn is still
// the server's exact formation at its own time; the clock between two of them is shown with
// the earlier one, never with a blend.

/** Display frames per second the blocks are spaced for (more are drawn with repeats). */
export const FRAMES_PER_S = 60;

export class FramesAhead {
  /**
   * `fetchBlock(times)` resolves to the formations at `times`; `blockFrames` are asked at
   * once, as soon as fewer than `lowFrames` are left ahead of the clock.
   */
  constructor(fetchBlock, blockFrames = 30, lowFrames = 20) {
    this.fetchBlock = fetchBlock;
    this.blockFrames = blockFrames;
    this.lowFrames = lowFrames;
    this.frames = [];   // in time order
    this.epoch = 0;     // bumps on every clear: a block asked before is dropped
    this.pending = false;
  }

  /** Forget every frame (the route, the time or the tempo changed). */
  clear() {
    this.frames = [];
    this.epoch += 1;
    this.pending = false;
  }

  /**
   * The latest frame at or before time `t_s`, or null; the frames before it are dropped.
   * `nextTimes(after_s, n)` gives the clock's next n times after `after_s` (or from `t_s`
   * itself when nothing is at hand), for the next block.
   */
  frameAt(t_s, nextTimes) {
    let k = -1;
    while (k + 1 < this.frames.length && this.frames[k + 1].time_s <= t_s) k += 1;
    if (k > 0) this.frames.splice(0, k);
    const frame = k >= 0 ? this.frames[0] : null;
    const ahead = this.frames.length - (k >= 0 ? 1 : 0);
    if (!this.pending && ahead < this.lowFrames) {
      const last = this.frames.length ? this.frames[this.frames.length - 1].time_s : null;
      const times = last !== null && last >= t_s ? nextTimes(last, this.blockFrames) : [t_s, ...nextTimes(t_s, this.blockFrames - 1)];
      if (times.length) this.fetch(times);
    }
    return frame;
  }

  async fetch(times) {
    const epoch = this.epoch;
    this.pending = true;
    try {
      const frames = await this.fetchBlock(times);
      if (epoch !== this.epoch) return;
      const last = this.frames.length ? this.frames[this.frames.length - 1].time_s : -Infinity;
      for (const f of frames) if (f.time_s > last) this.frames.push(f);
    } catch (e) {
      // A failed block (a busy server) is asked again half a second later.
      await new Promise((resolve) => setTimeout(resolve, 500));
    } finally {
      if (epoch === this.epoch) this.pending = false;
    }
  }
}
