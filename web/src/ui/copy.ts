/**
 * Copy to the clipboard: `navigator.clipboard.writeText` where the page may
 * use it (secure context, permission), else a hidden textarea and
 * `document.execCommand('copy')`.
 */

/** Copies `text`; resolves to whether it worked. */
export async function copyText(text: string, root: Node = document.body): Promise<boolean> {
  try {
    if (navigator.clipboard && window.isSecureContext) {
      await navigator.clipboard.writeText(text);
      return true;
    }
  } catch {
    // Denied or unavailable: fall through to the old way.
  }
  return copyWithTextarea(text, root);
}

function copyWithTextarea(text: string, root: Node): boolean {
  const area = document.createElement('textarea');
  area.value = text;
  area.setAttribute('readonly', '');
  area.style.position = 'fixed';
  area.style.opacity = '0';
  area.style.pointerEvents = 'none';
  const parent = root instanceof ShadowRoot || root instanceof HTMLElement ? root : document.body;
  const focused = (root instanceof ShadowRoot ? root.activeElement : document.activeElement) as HTMLElement | null;
  parent.appendChild(area);
  area.select();
  let ok = false;
  try {
    ok = document.execCommand('copy');
  } catch {
    ok = false;
  }
  area.remove();
  focused?.focus();
  return ok;
}
