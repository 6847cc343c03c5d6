/**
 * The command-line options of the study, the bench and the scripts: `--name value` and bare
 * `--flag`s, nothing more, so every instrument reads its arguments the same way.
 */
export interface Args {
  /** True when `--name` is present. */
  flag(name: string): boolean;
  /** The word after `--name`, or undefined when the option is absent. */
  option(name: string): string | undefined;
}

export function parseArgs(argv: readonly string[] = process.argv.slice(2)): Args {
  return {
    flag: (name) => argv.includes(`--${name}`),
    option(name) {
      const i = argv.indexOf(`--${name}`);
      if (i < 0) return undefined;
      const value = argv[i + 1];
      if (value === undefined || value.startsWith('--')) throw new Error(`--${name} needs a value`);
      return value;
    },
  };
}
