// Numbers and matrices as TeX source for the formulas (pure: models build their formulas with it, kit/formula renders).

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
