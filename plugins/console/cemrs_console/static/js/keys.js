// The console's shortcuts: Ctrl+Enter asks, Ctrl+S saves, Ctrl+Z undoes, Ctrl+Shift+Z or Ctrl+Y redoes
// (undo and redo not while typing in a field, where they are the field's own).

export function bindKeys({ ask, save, undo, redo }) {
  const $ = (id) => document.getElementById(id);
  document.addEventListener("keydown", (e) => {
    const typing = e.target instanceof HTMLInputElement || e.target instanceof HTMLSelectElement;
    const mod = e.ctrlKey || e.metaKey;
    if (mod && e.key === "Enter") { e.preventDefault(); ask(); }
    else if (mod && e.key.toLowerCase() === "s") { e.preventDefault(); if (!$("save").hidden) save(); }
    else if (mod && !typing && e.key.toLowerCase() === "z" && !e.shiftKey) { e.preventDefault(); if (!$("undo").disabled) undo(); }
    else if (mod && !typing && (e.key.toLowerCase() === "y" || (e.key.toLowerCase() === "z" && e.shiftKey))) {
      e.preventDefault();
      if (!$("redo").disabled) redo();
    }
  });
}
