/** PNG files and RGBA images in Node: encode, decode, flip GL rows, and lay images side by side for figures. */
import { PNG } from 'pngjs';

export interface Image {
  width: number;
  height: number;
  /** RGBA, rows top-down (as PNG stores them). */
  data: Uint8Array;
}

export function encodePng(image: Image): Buffer {
  const png = new PNG({ width: image.width, height: image.height });
  png.data.set(image.data);
  return PNG.sync.write(png);
}

export function decodePng(buffer: Buffer): Image {
  const png = PNG.sync.read(buffer);
  return { width: png.width, height: png.height, data: new Uint8Array(png.data) };
}

/** Flips GL's bottom-up rows into top-down order. */
export function flipRows(data: Uint8Array, width: number, height: number): Uint8Array {
  const out = new Uint8Array(data.length);
  const row = width * 4;
  for (let y = 0; y < height; y++) out.set(data.subarray((height - 1 - y) * row, (height - y) * row), y * row);
  return out;
}

/** Images in a row, top-aligned, with a 4-pixel dark gutter between them. */
export function sideBySide(images: readonly Image[]): Image {
  const gutter = 4;
  const height = Math.max(...images.map((m) => m.height));
  const width = images.reduce((sum, m) => sum + m.width, 0) + gutter * (images.length - 1);
  const data = new Uint8Array(width * height * 4);
  for (let p = 0; p < width * height; p++) data.set([24, 24, 28, 255], p * 4);
  let x0 = 0;
  for (const image of images) {
    for (let y = 0; y < image.height; y++) data.set(image.data.subarray(y * image.width * 4, (y + 1) * image.width * 4), (y * width + x0) * 4);
    x0 += image.width + gutter;
  }
  return { width, height, data };
}
