/**
 * Bytes to base64 and back in a page, for handing buffers and PNGs back through page.evaluate (which
 * carries strings well and typed arrays badly). Used by the demo's test API, the bench pages and
 * the command-line renderer's page.
 */
export function bytesToBase64(data: ArrayBufferView): string {
  const bytes = new Uint8Array(data.buffer, data.byteOffset, data.byteLength);
  let text = '';
  for (let i = 0; i < bytes.length; i += 0x8000) text += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(text);
}

/** The other way: base64 from Node (Buffer.toString('base64')) to bytes in the page. */
export function base64ToBytes(text: string): Uint8Array {
  const binary = atob(text);
  const bytes = new Uint8Array(binary.length);
  for (let i = 0; i < binary.length; i++) bytes[i] = binary.charCodeAt(i);
  return bytes;
}

export async function blobToBase64(blob: Blob): Promise<string> {
  return bytesToBase64(new Uint8Array(await blob.arrayBuffer()));
}

/** The canvas as a PNG, base64. */
export function canvasToPngBase64(canvas: HTMLCanvasElement): Promise<string> {
  return new Promise((resolve, reject) => canvas.toBlob((blob) => (blob ? resolve(blobToBase64(blob)) : reject(new Error('canvas.toBlob failed'))), 'image/png'));
}
