// Undo and redo across every edit: snapshots of the editable model (edits, zones, seed).
export class History {
  constructor(limit = 200) { this.past = []; this.future = []; this.limit = limit; }
  reset(model) { this.past = [JSON.stringify(model)]; this.future = []; }
  push(model) {
    const s = JSON.stringify(model);
    if (s === this.past[this.past.length - 1]) return;
    this.past.push(s);
    if (this.past.length > this.limit) this.past.shift();
    this.future = [];
  }
  canUndo() { return this.past.length > 1; }
  canRedo() { return this.future.length > 0; }
  undo() { if (!this.canUndo()) return null; this.future.push(this.past.pop()); return JSON.parse(this.past[this.past.length - 1]); }
  redo() { if (!this.canRedo()) return null; const s = this.future.pop(); this.past.push(s); return JSON.parse(s); }
}
