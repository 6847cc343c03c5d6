// n8ao ships no types: the part of its API the bench uses.
declare module 'n8ao' {
  import type { Camera, Scene } from 'three';
  import { Pass } from 'three/examples/jsm/postprocessing/Pass.js';
  export class N8AOPass extends Pass {
    constructor(scene: Scene, camera: Camera, width?: number, height?: number);
    configuration: { aoSamples: number; denoiseSamples: number; renderMode: number; [key: string]: unknown };
  }
}
