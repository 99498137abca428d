/**
 * Saving text as a file the user downloads: a Blob behind an object URL
 * and a temporary `<a download>`; the URL is revoked after the click.
 */

/** Offers `text` as a download named `name`. */
export function download(name: string, text: string, type: string): void {
  const url = URL.createObjectURL(new Blob([text], { type }));
  const link = document.createElement('a');
  link.href = url;
  link.download = name;
  link.hidden = true;
  document.body.append(link);
  link.click();
  link.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}

/** A CSV field, quoted when it holds a delimiter, a quote, a comment sign or outer blanks (RFC 4180). */
export function csvField(text: string): string {
  const plain = text !== '' && text.trim() === text && !/[,;\t"#\n\r ]/.test(text);
  return plain ? text : `"${text.replaceAll('"', '""')}"`;
}
