// Numbers and matrices as TeX source for the formulas (pure: models build their formulas with it, kit/formula renders),
// and numbers across many decades as text and TeX (4.14·10⁻⁴).

/** A number for TeX: trimmed decimals, a real minus sign, braces so "-" is never read as an operator. */
export function texNum(v: number, digits = 3): string {
  if (Number.isNaN(v)) return '\\text{NaN}';
  if (!Number.isFinite(v)) return v > 0 ? '\\infty' : '-\\infty';
  let s = v.toFixed(digits);
  if (s.includes('.')) s = s.replace(/0+$/, '').replace(/\.$/, '');
  if (s === '-0') s = '0';
  return `{${s}}`;
}

/** A matrix as TeX (rows of numbers) in a bmatrix. */
export function texMatrix(rows: ReadonlyArray<ReadonlyArray<number>>, digits = 3): string {
  return `\\begin{bmatrix}${rows.map((r) => r.map((v) => texNum(v, digits)).join(' & ')).join(' \\\\ ')}\\end{bmatrix}`;
}

function parts(v: number, digits: number): { m: string; e: number } | null {
  if (v === 0 || !Number.isFinite(v)) return null;
  const a = Math.abs(v);
  if (a >= 1e-3 && a < 1e4) return null;
  const e = Math.floor(Math.log10(a));
  let m = v / Math.pow(10, e);
  let ee = e;
  if (Math.abs(Number(m.toFixed(digits - 1))) >= 10) {
    m /= 10;
    ee += 1;
  }
  return { m: m.toFixed(digits - 1), e: ee };
}

const SUP: Record<string, string> = {
  '-': '⁻',
  '0': '⁰',
  '1': '¹',
  '2': '²',
  '3': '³',
  '4': '⁴',
  '5': '⁵',
  '6': '⁶',
  '7': '⁷',
  '8': '⁸',
  '9': '⁹',
};

/** An integer in superscript digits (an exponent in plain text: 10⁻⁴). */
export function superscript(k: number): string {
  return String(k)
    .split('')
    .map((c) => SUP[c] ?? c)
    .join('');
}

/** A number of any size with `digits` significant digits: 0.0414, 12.3, 4.14·10⁻⁴, 1.20·10⁵. */
export function sig(v: number, digits = 3): string {
  const p = parts(v, digits);
  if (p === null) {
    if (v === 0) return '0';
    const d = Math.max(0, digits - 1 - Math.floor(Math.log10(Math.abs(v))));
    return Number(v.toFixed(d)).toString().replace('-', '−');
  }
  return `${p.m.replace('-', '−')}·10${superscript(p.e)}`;
}

/** The same as TeX. */
export function texSig(v: number, digits = 3): string {
  const p = parts(v, digits);
  if (p === null) return `{${sig(v, digits).replace('−', '-')}}`;
  return `{${p.m}\\cdot 10^{${p.e}}}`;
}
