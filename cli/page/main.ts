/**
 * The page `alchemy-ao render` drives: it loads ?obj=URL, renders one frame with the settings and
 * camera of the query (src/url-state.ts) at ?w x ?h, and leaves window.alchemyRender with the
 * PNG, or with the RMSE against ?compare=URL and a difference image.
 */
import { canvasToPngBase64 } from '../../harness/in-page/encode.js';
import { rmse } from '../../harness/metrics.js';
import { boundingSphere, createGpuScene, createPipeline, defaultParams, withParams } from 'alchemy-ao';
import { loadModel, orbitAround, orbitCamera, stateFromQuery } from 'alchemy-ao/scene';

const query = new URLSearchParams(location.search);
const canvas = document.getElementById('canvas') as HTMLCanvasElement;

/** RGBA bytes of a PNG, top-down, exactly as stored (no colour management, no premultiplication). */
async function decode(url: string): Promise<ImageData> {
  const response = await fetch(url);
  if (!response.ok) throw new Error(`reference image: HTTP ${response.status}`);
  const bitmap = await createImageBitmap(await response.blob(), { colorSpaceConversion: 'none', premultiplyAlpha: 'none' });
  const scratch = new OffscreenCanvas(bitmap.width, bitmap.height).getContext('2d', { colorSpace: 'srgb' })!;
  scratch.drawImage(bitmap, 0, 0);
  return scratch.getImageData(0, 0, bitmap.width, bitmap.height);
}

async function main() {
  const { patch, orbit, problems } = stateFromQuery(location.search, new Set(['obj', 'w', 'h', 'compare']));
  if (problems.length) throw new Error(problems.join('; '));
  canvas.width = Number(query.get('w') ?? 512);
  canvas.height = Number(query.get('h') ?? 512);
  const gl = canvas.getContext('webgl2', { antialias: false, preserveDrawingBuffer: true });
  if (!gl) throw new Error('this Chrome has no WebGL2');
  const { mesh, images } = await loadModel(query.get('obj') ?? '');
  const params = withParams(defaultParams(), patch);
  const camera = orbitCamera(orbit ?? orbitAround(mesh.bounds), canvas.width / canvas.height, boundingSphere(mesh.bounds).radius);
  const pipeline = createPipeline(gl, canvas.width, canvas.height);
  pipeline.render(createGpuScene(gl, mesh, images), camera, params);
  const error = gl.getError();
  if (error !== gl.NO_ERROR) throw new Error(`GL error 0x${error.toString(16)}`);
  const result: Record<string, unknown> = { png: await canvasToPngBase64(canvas), width: canvas.width, height: canvas.height, warnings: mesh.warnings };

  const compare = query.get('compare');
  if (compare) {
    const reference = await decode(compare);
    if (reference.width !== canvas.width || reference.height !== canvas.height) throw new Error(`reference is ${reference.width} x ${reference.height}, the render ${canvas.width} x ${canvas.height}`);
    const pixels = new Uint8Array(canvas.width * canvas.height * 4);
    gl.readPixels(0, 0, canvas.width, canvas.height, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
    // Both images as RGB in [0, 1], rows top-down (GL rows run bottom-up), and the difference x 4
    // so small drift is visible.
    const rendered = new Float32Array(canvas.width * canvas.height * 3);
    const expected = new Float32Array(rendered.length);
    const diff = new ImageData(canvas.width, canvas.height);
    for (let y = 0; y < canvas.height; y++) {
      for (let x = 0; x < canvas.width; x++) {
        const a = ((canvas.height - 1 - y) * canvas.width + x) * 4;
        const b = (y * canvas.width + x) * 4;
        for (let c = 0; c < 3; c++) {
          const i = (y * canvas.width + x) * 3 + c;
          rendered[i] = pixels[a + c]! / 255;
          expected[i] = reference.data[b + c]! / 255;
          diff.data[b + c] = Math.min(255, Math.abs(rendered[i]! - expected[i]!) * 255 * 4);
        }
        diff.data[b + 3] = 255;
      }
    }
    const scratch = document.createElement('canvas');
    [scratch.width, scratch.height] = [canvas.width, canvas.height];
    scratch.getContext('2d')!.putImageData(diff, 0, 0);
    result.rmse = rmse(expected, rendered);
    result.diffPng = await canvasToPngBase64(scratch);
  }
  Object.assign(window, { alchemyRender: result });
}

main().catch((error: unknown) => Object.assign(window, { alchemyRender: { error: String((error as Error)?.message ?? error) } }));
