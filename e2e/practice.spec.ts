// Practice as a student: answer an exercise right and wrong, see the marking, progress survives reloads.
import { EXERCISE_TYPES } from '../src/quiz';
import { expect, test } from './fixtures';

// One row per exercise type, one line per chapter with exercises, however many the quiz has.
const TYPES = EXERCISE_TYPES.length;
const CHAPTERS = new Set(EXERCISE_TYPES.map((t) => t.chapter)).size;

test.beforeEach(async ({ page }) => {
  await page.goto('/#/');
  await page.getByLabel(/^(Sprache|Language)$/).selectOption('en');
});

test('a wrong answer is marked and the first wrong step is named; a right one scores 100 %', async ({
  page,
}) => {
  // Bresenham, first octant: the line in the question is known, so the right pixels can be computed here.
  await page.goto('/#/practice/exercise?type=bresenham-d&level=1&seed=17');
  // innerText reads once (no retry): wait until the widget has mounted this exercise.
  await expect(page.locator('.widget[data-ready="true"] .question')).toContainText('after');
  const question = await page.locator('.question').innerText();
  const m = /from \((-?\d+), (-?\d+)\) to \((-?\d+), (-?\d+)\)/.exec(question);
  const k = Number(/after (\d+) step/.exec(question)?.[1]);
  expect(m).not.toBeNull();
  const [x0, y0, x1, y1] = (m ?? []).slice(1).map(Number) as [number, number, number, number];
  // An independent first-octant Bresenham as in the lecture: D = dx − 2dy, D < 0 steps y.
  const dx = x1 - x0;
  const dy = y1 - y0;
  let D = dx - 2 * dy;
  for (let i = 0; i < k; i++) D += D < 0 ? 2 * (dx - dy) : -2 * dy;

  const field = page.getByRole('textbox', { name: 'D' });
  await field.fill(String(D + 1));
  await page.getByRole('button', { name: 'Check' }).click();
  await expect(page.locator('.result')).toContainText('Result: 0 % right.');
  await expect(page.locator('.result')).toContainText('The first wrong step is step');
  await expect(field).toHaveAttribute('aria-invalid', 'true');
  await expect(page.locator('.mark.bad')).toContainText('wrong');

  await field.fill(String(D));
  await page.getByRole('button', { name: 'Check' }).click();
  await expect(page.locator('.result')).toContainText('All right! Result: 100 % right.');
  await expect(field).toHaveAttribute('aria-invalid', 'false');
});

test('the worked solution opens step by step with the presenter keys and all at once with the button', async ({
  page,
}) => {
  await page.goto('/#/practice/exercise?type=colour-rgb-hsv&seed=3');
  // The presenter keys drive the mounted widget: wait until it is there.
  await expect(page.locator('.widget[data-ready="true"]')).toBeVisible();
  await expect(page.locator('.solution-box')).toBeHidden();
  await page.locator('body').press('p');
  await page.keyboard.press('ArrowRight');
  await expect(page.locator('.solution li:visible')).toHaveCount(1);
  await page.keyboard.press('ArrowRight');
  await expect(page.locator('.solution li:visible')).toHaveCount(2);
  await page.keyboard.press('Home');
  await expect(page.locator('.solution-box')).toBeHidden();
  await page.keyboard.press('Escape');
  await page.getByRole('button', { name: 'Show solution' }).click();
  await expect(page.locator('.solution li:visible')).toHaveCount(3);
});

test('the same number gives the same exercise; "next" gives another and updates the link', async ({
  page,
  context,
}) => {
  await page.goto('/#/practice/exercise?type=scanline-aet&level=3&seed=42');
  await expect(page.locator('.widget[data-ready="true"] .question')).not.toBeEmpty();
  const q1 = await page.locator('.question').innerText();
  const other = await context.newPage();
  await other.goto('/#/practice/exercise?type=scanline-aet&level=3&seed=42');
  await expect(other.locator('.question')).toHaveText(q1);
  await page.getByRole('button', { name: 'Next exercise' }).click();
  await expect(page.locator('.question')).not.toHaveText(q1);
  await expect(page).toHaveURL(/seed=(?!42\b)\d+/);
});

test('progress survives a reload and a corrupted storage entry', async ({ page }) => {
  await page.goto('/#/practice/exercise?type=colour-cmy-cmyk&seed=5');
  await page.getByRole('textbox', { name: 'K' }).fill('0');
  await page.getByRole('button', { name: 'Check' }).click();
  await page.goto('/#/practice/overview');
  const row = page.locator('tr[data-skill="colour-cmy-cmyk"]');
  await expect(row).toContainText('1');
  await page.reload();
  await expect(row.locator('td').first()).toHaveText('1');
  await page.evaluate(() =>
    localStorage.setItem('cgc:progress', '{"version":1,"skills":{"colour-cmy-cmyk":{"attempts":"x"}}'),
  );
  await page.reload();
  await expect(row.locator('td').first()).toHaveText('0');
  await page.evaluate(() => localStorage.setItem('cgc:progress', 'not json at all'));
  await page.reload();
  await expect(page.locator('.progress-table')).toBeVisible();
  await expect(page.locator('.suggestion a')).toBeVisible();
});

test('importing a broken progress file says so and changes nothing', async ({ page }) => {
  await page.goto('/#/practice/overview');
  await page.getByLabel('Import progress (JSON file)').setInputFiles({
    name: 'p.json',
    mimeType: 'application/json',
    buffer: Buffer.from('{"__proto__":{"x":1}}'),
  });
  await expect(page.getByRole('alert')).toContainText('not a valid progress file');
  await page.getByLabel('Import progress (JSON file)').setInputFiles({
    name: 'p.json',
    mimeType: 'application/json',
    buffer: Buffer.from(
      JSON.stringify({
        version: 1,
        skills: { 'bresenham-pixels': { attempts: 4, correct: 4, last: 1, bestLevel: 2 } },
      }),
    ),
  });
  await expect(page.getByText('Progress imported: 1 exercise types.')).toBeVisible();
  await expect(page.locator('tr[data-skill="bresenham-pixels"]')).toContainText('confident');
});

test('exam mode hides the solutions until handing in, then marks every exercise', async ({ page }) => {
  await page.goto('/#/practice/exam?count=2&minutes=5&types=colour-cmy-cmyk,viewing-ndc');
  await page.getByRole('button', { name: 'Start the exam' }).click();
  await expect(page.locator('.exam-clock')).toContainText(/Time left: [45]:\d\d/);
  await expect(page.locator('.exercise')).toHaveCount(2);
  await expect(page.locator('.solution-box:visible')).toHaveCount(0);
  await expect(page.getByRole('button', { name: 'Check' })).toHaveCount(0);
  await page.getByRole('button', { name: 'Hand in' }).click();
  await expect(page.locator('.exam-summary')).toHaveText('Handed in: 0 of 2 points (0 %).');
  await expect(page.locator('.solution-box:visible')).toHaveCount(2);
  await expect(page.locator('.exercise input').first()).toBeDisabled();
});

test('lecturer sets: Moodle XML download and a worksheet in print layout', async ({ page }) => {
  await page.goto('/#/practice/sets?types=bresenham-pixels,raytrace-sphere&variants=2');
  await expect(page.locator('.worksheet .sheet-list > li')).toHaveCount(4);
  await expect(page.locator('.solution-sheet .sheet-list > li')).toHaveCount(4);
  const [download] = await Promise.all([
    page.waitForEvent('download'),
    page.getByRole('button', { name: 'Download Moodle XML' }).click(),
  ]);
  const stream = await download.createReadStream();
  let xml = '';
  for await (const chunk of stream) xml += String(chunk);
  expect(xml.startsWith('<?xml version="1.0" encoding="UTF-8"?>')).toBe(true);
  expect(xml.match(/<question type="cloze">/g)?.length).toBe(4);
  expect(xml).toContain('{1:SHORTANSWER:=');
  expect(xml).toContain('{1:NUMERICAL:=');
  await page.emulateMedia({ media: 'print' });
  await expect(page.locator('.app-header')).toBeHidden();
  await expect(page.locator('.sets-controls')).toBeHidden();
  await expect(page.locator('.worksheet')).toBeVisible();
  expect(await page.locator('.solution-sheet').evaluate((el) => getComputedStyle(el).breakBefore)).toBe(
    'page',
  );
});

test('"which shading?" shows a rendered picture and marks the choice', async ({ page }) => {
  await page.goto('/#/practice/exercise?type=shading-which&seed=4');
  const figure = page.getByRole('img', { name: 'Picture for the exercise: a shaded mesh' });
  await expect(figure).toBeVisible();
  const coloured = await figure.evaluate((el) => {
    const c = el as HTMLCanvasElement;
    const d = c.getContext('2d')?.getImageData(0, 0, c.width, c.height).data ?? new Uint8ClampedArray();
    let n = 0;
    for (let i = 0; i < d.length; i += 4) if (d[i] !== 255 || d[i + 1] !== 255 || d[i + 2] !== 255) n++;
    return n;
  });
  expect(coloured).toBeGreaterThan(5000);
  await page.getByLabel('Method').selectOption({ index: 1 });
  await page.getByRole('button', { name: 'Check' }).click();
  await expect(page.locator('.result')).toContainText(/Result: (0|100) % right\./);
});

test('one self-study type per chapter: a wrong field is flagged, the right answers score 100 %', async ({
  page,
}) => {
  const D = Math.PI / 180;
  // Each case: an exercise link and the right answers computed here from the question text (the lecture's formulas).
  const cases: Array<{ url: string; answers: (q: string) => Array<[string, number]> }> = [
    {
      url: '/#/practice/exercise?type=raster-wu&seed=12',
      answers: (q) => {
        const [x0, y0, x1, y1] = (/from \((-?\d+), (-?\d+)\) to \((-?\d+), (-?\d+)\)/.exec(q) ?? [])
          .slice(1)
          .map(Number) as [number, number, number, number];
        const c = Number(/column x = (-?\d+)/.exec(q)?.[1]);
        const y = y0 + ((c - x0) * (y1 - y0)) / (x1 - x0);
        const f = y - Math.floor(y);
        // The labels write y_low with a real subscript: the accessible name is "ylow".
        return [
          ['ylow', Math.floor(y)],
          ['I(ylow)', 1 - f],
          ['I(ylow + 1)', f],
        ];
      },
    },
    {
      url: '/#/practice/exercise?type=transform-quaternion&seed=3',
      answers: (q) => {
        const deg = Number(/rotation by (-?\d+)°/.exec(q)?.[1]);
        const axis = /about the ([xyz]) axis/.exec(q)?.[1];
        const s = Math.sin((deg / 2) * D);
        return [
          ['w', Math.cos((deg / 2) * D)],
          ['x', axis === 'x' ? s : 0],
          ['y', axis === 'y' ? s : 0],
          ['z', axis === 'z' ? s : 0],
        ];
      },
    },
    {
      url: '/#/practice/exercise?type=viewing-camera&level=3&seed=5',
      answers: (q) => {
        const [fov, aspect, n, f] = (
          /fovy = (\d+)°, aspect = ([\d.]+), n = ([\d.]+), f = (\d+)/.exec(q) ?? []
        )
          .slice(1)
          .map(Number) as [number, number, number, number];
        const cot = 1 / Math.tan((fov / 2) * D);
        return [
          ['p11', cot / aspect],
          ['p22', cot],
          ['p33', (f + n) / (n - f)],
          ['p34', (2 * f * n) / (n - f)],
        ];
      },
    },
    {
      url: '/#/practice/exercise?type=shading-torrance&seed=8',
      answers: (q) => {
        const [n, th] = (/n = ([\d.]+) and the angle θ = (\d+)°/.exec(q) ?? []).slice(1).map(Number) as [
          number,
          number,
        ];
        const f0 = ((n - 1) / (n + 1)) ** 2;
        return [
          ['F0', f0],
          ['F', f0 + (1 - f0) * (1 - Math.cos(th * D)) ** 5],
        ];
      },
    },
    {
      url: '/#/practice/exercise?type=raytrace-snell&seed=2',
      answers: (q) => {
        const [n1, n2, t1] = (/\(n1 = ([\d.]+)\).*\(n2 = ([\d.]+)\) at θ1 = (\d+)°/.exec(q) ?? [])
          .slice(1)
          .map(Number) as [number, number, number];
        return [
          ['θ2 (°)', Math.asin((n1 / n2) * Math.sin(t1 * D)) / D],
          ['R0', ((n1 - n2) / (n1 + n2)) ** 2],
        ];
      },
    },
  ];
  for (const c of cases) {
    await page.goto(c.url);
    const answers = c.answers(await page.locator('.question').innerText());
    for (const [i, [name, v]] of answers.entries())
      await page
        .getByRole('textbox', { name, exact: true })
        .fill(String(i === 0 ? v + 1 : Number(v.toFixed(4))));
    await page.getByRole('button', { name: 'Check' }).click();
    await expect(page.locator('.result')).toContainText('The first wrong step is step');
    await expect(page.getByRole('textbox', { name: answers[0]![0], exact: true })).toHaveAttribute(
      'aria-invalid',
      'true',
    );
    await page
      .getByRole('textbox', { name: answers[0]![0], exact: true })
      .fill(String(Number(answers[0]![1].toFixed(4))));
    await page.getByRole('button', { name: 'Check' }).click();
    await expect(page.locator('.result')).toContainText('All right! Result: 100 % right.');
  }
  // Right last time: nothing is due today; the suggestion is a type never tried, at level 1.
  await page.goto('/#/practice/overview');
  await expect(page.locator('.due-today li')).toHaveCount(CHAPTERS);
  await expect(page.locator('.due-today li[data-chapter="raster"]')).toHaveText('Rasterisation: 0');
  await expect(page.locator('.suggestion')).toContainText('(level 1, new)');
});

test('importing over stored progress shows what the file holds and asks; merging keeps both', async ({
  page,
}) => {
  await page.goto('/#/practice/overview');
  const rec = (n: number) => ({ attempts: n, correct: n, last: 1, bestLevel: 1 });
  await page.evaluate(
    (stored) => localStorage.setItem('cgc:progress', stored),
    JSON.stringify({ version: 1, skills: { 'colour-cmy-cmyk': rec(3), 'viewing-ndc': rec(2) } }),
  );
  await page.reload();
  const input = page.getByLabel('Import progress (JSON file)');
  const file = (skills: object) => ({
    name: 'p.json',
    mimeType: 'application/json',
    buffer: Buffer.from(JSON.stringify({ version: 1, skills })),
  });
  // No usable entry: nothing changes and it says so.
  await input.setInputFiles(file({ nope: rec(1) }));
  await expect(page.getByText('The file holds no usable entry (1 skipped)')).toBeVisible();
  await expect(page.locator('tr[data-skill="viewing-ndc"] td').first()).toHaveText('2');
  // One type over two: it asks, names what replacing loses, and merging keeps all three.
  await input.setInputFiles(file({ 'bresenham-pixels': rec(4) }));
  await expect(page.getByText(/The file holds 1 exercise types: .*\(4 attempts\)/)).toBeVisible();
  await expect(page.getByText(/Replacing would lose or reduce your progress in/)).toBeVisible();
  await page.getByRole('button', { name: 'Merge' }).click();
  await expect(page.getByText('Progress merged: 1 exercise types taken from the file.')).toBeVisible();
  for (const [id, n] of [
    ['colour-cmy-cmyk', '3'],
    ['viewing-ndc', '2'],
    ['bresenham-pixels', '4'],
  ] as const)
    await expect(page.locator(`tr[data-skill="${id}"] td`).first()).toHaveText(n);
});

// Issue 21 items 2, 4, 6, 8, 12–15 and issue 18 item 17, as a student and a lecturer see them.
test('at 390 px the exercise page does not scroll sideways; in a matrix a "✗ wrong" keeps its row in line', async ({
  page,
}) => {
  await page.setViewportSize({ width: 390, height: 844 });
  await page.goto('/#/practice/exercise?type=transform-compose&level=2&seed=4');
  await expect(page.locator('.widget[data-ready="true"] .answer-matrix')).toBeVisible();
  const width = () => page.evaluate(() => document.documentElement.scrollWidth);
  expect(await width()).toBeLessThanOrEqual(390);
  // The identity: some entries right, some wrong.
  for (const i of [1, 2, 3])
    for (const j of [1, 2, 3])
      await page.getByRole('textbox', { name: `M[${i},${j}]`, exact: true }).fill(i === j ? '1' : '0');
  await page.getByRole('button', { name: 'Check' }).click();
  await expect(page.locator('.answer-matrix .mark.bad').first()).toBeVisible();
  expect(await width()).toBeLessThanOrEqual(390);
  const tops = await page
    .locator('.answer-matrix input')
    .evaluateAll((els) => els.map((e) => Math.round(e.getBoundingClientRect().top)));
  for (const row of [0, 3, 6]) expect(new Set(tops.slice(row, row + 3)).size).toBe(1);
  // The identity is not the product in the other order: no order mistake is named.
  await expect(page.locator('.first-wrong')).toContainText('Multiplied out');
  await expect(page.locator('.first-wrong')).not.toContainText('factor applied first');
});

test('the progress table shows every exercise type with its number heads over the numbers', async ({
  page,
}) => {
  await page.goto('/#/practice/overview');
  const rows = page.locator('.progress-table tbody tr');
  await expect(rows).toHaveCount(TYPES);
  // Nothing is scrolled away inside the table's box: the last type is on the page.
  const wrap = await page
    .locator('.progress-wrap')
    .evaluate((el) => ({ scroll: el.scrollHeight, client: el.clientHeight }));
  expect(wrap.scroll).toBeLessThanOrEqual(wrap.client + 1);
  const right = (sel: string) =>
    page.locator(sel).evaluate((el) => Math.round(el.getBoundingClientRect().right - 0));
  const textRight = (sel: string) =>
    page.locator(sel).evaluate((el) => {
      const r = document.createRange();
      r.selectNodeContents(el);
      return Math.round(r.getBoundingClientRect().right);
    });
  for (const col of [2, 3]) {
    const head = `.progress-table thead th:nth-child(${col})`;
    const cell = `.progress-table tbody tr:first-child td:nth-child(${col})`;
    expect(await right(head)).toBe(await right(cell));
    expect(Math.abs((await textRight(head)) - (await textRight(cell)))).toBeLessThanOrEqual(1);
  }
});

test('exercise texts show real subscripts, German labels, visible edge names and ordinals', async ({
  page,
}) => {
  await page.goto('/#/practice/exercise?type=shading-phong&level=2&seed=4');
  const question = page.locator('.widget[data-ready="true"] .question');
  await expect(question.locator('sub').first()).toBeVisible();
  // Nowhere on the widget (question, labels, live region) a raw "_" or "^" between letters.
  await expect(page.locator('.widget .live')).toContainText('Normal n');
  expect(await page.locator('.widget').innerText()).not.toMatch(/[A-Za-z0-9)]\s*[_^]\s*[A-Za-z0-9{]/);
  await page.goto('/#/practice/exercise?type=scanline-aet&level=3&seed=1');
  await expect(page.locator('.answer-table thead th').first()).toHaveText('Edge');
  const heads = page.locator('.answer-table tbody th');
  await expect(heads.first()).toHaveText(/^[A-E]{2}$/);
  await expect(page.locator('.question')).toContainText('Polygon A = (');
  await page.getByRole('button', { name: 'Show solution' }).click();
  await expect(page.locator('.solution')).toContainText(/entered: [A-E]{2}/);
  await page.goto('/#/practice/exercise?type=bresenham-d&level=2&seed=5');
  await expect(page.locator('.question')).toContainText(
    /after (1 step|\d+ steps), i\.e\. after the decision at the \d+(st|nd|rd|th) pixel/,
  );
  // The set-up is step 0 of the list, as it is of the trace.
  expect(await page.locator('ol.solution').getAttribute('start')).toBe('0');
  await page.getByLabel(/^(Sprache|Language)$/).selectOption('de');
  await page.goto('/#/practice/exercise?type=shading-phong&level=2&seed=4');
  for (const name of ['ambient', 'diffus', 'spekular', 'Summe'])
    await expect(page.getByRole('textbox', { name, exact: true })).toBeVisible();
});

test('after handing in, the exam clock stops and says "handed in"; a mixed exam spans chapters', async ({
  page,
}) => {
  await page.goto('/#/practice/exam?count=2&minutes=5&seed=3');
  await page.getByRole('button', { name: 'Start the exam' }).click();
  await expect(page.locator('.exercise')).toHaveCount(2);
  const titles = await page.locator('.exercise h3').allInnerTexts();
  // Not the first two types of the list (both colour).
  expect(titles.filter((t) => /HSV|CMY/.test(t)).length).toBeLessThan(2);
  await page.getByRole('button', { name: 'Hand in' }).click();
  const clock = page.locator('.exam-clock');
  await expect(clock).toHaveText(/^Handed in – the clock is stopped \([45]:\d\d left\)\.$/);
  const first = await clock.innerText();
  await page.waitForTimeout(1500);
  await expect(clock).toHaveText(first);
  await expect(page.getByText(/^Time left/)).toHaveCount(0);
});

test('the Moodle note is beside its button and not on the printed sheet', async ({ page }) => {
  await page.goto('/#/practice/sets?types=shading-which,viewing-ndc&variants=1');
  const note = page.locator('.moodle-note');
  await expect(note).toContainText('Pictures are embedded as PNG files');
  await page.emulateMedia({ media: 'print' });
  await expect(note).toBeHidden();
  await expect(page.locator('.worksheet canvas.exercise-figure')).toBeVisible();
});
