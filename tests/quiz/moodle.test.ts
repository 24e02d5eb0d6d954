import { inflateSync } from 'node:zlib';
import { describe, expect, it } from 'vitest';
import { EXERCISE_TYPES, exerciseType, type Level } from '../../src/quiz';
import { toMoodleXml, xmlEscape } from '../../src/quiz/moodle';

/** An independent well-formedness check: tags balance, attributes are quoted, entities are known, CDATA closes. */
function wellFormed(xml: string): string | null {
  let s = xml.replace(/^<\?xml[^?]*\?>/, '');
  const cdataParts: string[] = [];
  s = s.replace(/<!\[CDATA\[([\s\S]*?)]]>/g, (_m, body: string) => {
    cdataParts.push(body);
    return '';
  });
  if (s.includes('<![CDATA[')) return 'unclosed CDATA';
  const stack: string[] = [];
  const tag = /<(\/?)([A-Za-z_][\w.-]*)((?:\s+[\w:-]+="[^"<]*")*)\s*(\/?)>/g;
  let last = 0;
  for (let m = tag.exec(s); m !== null; m = tag.exec(s)) {
    const text = s.slice(last, m.index);
    if (/[<>]/.test(text)) return `stray angle bracket near ${text.slice(0, 40)}`;
    if (/&(?!(amp|lt|gt|quot|apos);)/.test(text)) return `bad entity near ${text.slice(0, 40)}`;
    last = tag.lastIndex;
    const [, close, name = '', , selfClose] = m;
    if (selfClose === '/') continue;
    if (close === '/') {
      if (stack.pop() !== name) return `mismatched </${name}>`;
    } else stack.push(name);
  }
  if (/[<>]/.test(s.slice(last))) return 'trailing markup';
  return stack.length === 0 ? null : `unclosed <${stack.join('>, <')}>`;
}

describe('Moodle XML export', () => {
  const exercises = EXERCISE_TYPES.flatMap((t) => ([1, 2, 3] as Level[]).map((l) => t.generate(100 + l, l)));

  it.each(['de', 'en'] as const)(
    'is well-formed (%s), one question per exercise, each with an answer blank',
    (lang) => {
      const xml = toMoodleXml(exercises, lang, 'CG <Test> & "Übung"');
      expect(wellFormed(xml)).toBeNull();
      const questions = xml.match(/<question type="cloze">/g) ?? [];
      expect(questions.length).toBe(exercises.length);
      for (const q of xml.split('<question type="cloze">').slice(1)) {
        expect(q).toMatch(/\{1:(NUMERICAL|MULTICHOICE|SHORTANSWER):([^}]*~)?=/);
        expect(q).toContain('<generalfeedback');
      }
    },
  );

  it('the checker catches broken XML (so the test above can fail)', () => {
    expect(wellFormed('<quiz><a></quiz>')).not.toBeNull();
    expect(wellFormed('<quiz>a & b</quiz>')).not.toBeNull();
    expect(wellFormed('<quiz><![CDATA[x</quiz>')).not.toBeNull();
  });

  it('escapes markup and keeps "]]>" inside CDATA harmless', () => {
    expect(xmlEscape('<a href="x">&\'')).toBe('&lt;a href=&quot;x&quot;&gt;&amp;&apos;');
    const ex = { ...exercises[0]!, question: { de: 'a ]]> b <script>', en: 'a ]]> b <script>' } };
    expect(wellFormed(toMoodleXml([ex], 'en', 'x'))).toBeNull();
  });

  it('embeds the picture of "which shading method?" as a PNG file that decodes to the rendered size', () => {
    const ex = exerciseType('shading-which')!.generate(7, 2);
    const xml = toMoodleXml([ex], 'de', 'x');
    expect(wellFormed(xml)).toBeNull();
    const file = /<file name="([^"]+)" path="\/" encoding="base64">([A-Za-z0-9+/=]+)<\/file>/.exec(xml);
    expect(file).not.toBeNull();
    const [, name = '', data = ''] = file ?? [];
    expect(xml).toContain(`src="@@PLUGINFILE@@/${name}"`);
    const png = Buffer.from(data, 'base64');
    expect([...png.subarray(0, 8)]).toEqual([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]);
    // Walk the chunks independently: IHDR first, IDATs concatenated, IEND last.
    let o = 8;
    const chunks: Array<{ type: string; data: Buffer }> = [];
    while (o < png.length) {
      const len = png.readUInt32BE(o);
      chunks.push({
        type: png.subarray(o + 4, o + 8).toString('latin1'),
        data: png.subarray(o + 8, o + 8 + len),
      });
      o += 12 + len;
    }
    expect(o).toBe(png.length);
    expect(chunks[0]?.type).toBe('IHDR');
    expect(chunks[chunks.length - 1]?.type).toBe('IEND');
    const ihdr = chunks[0]!.data;
    const w = ihdr.readUInt32BE(0);
    const hgt = ihdr.readUInt32BE(4);
    expect([w, hgt, ihdr[8], ihdr[9]]).toEqual([200, 200, 8, 2]);
    const raw = inflateSync(Buffer.concat(chunks.filter((c) => c.type === 'IDAT').map((c) => c.data)));
    expect(raw.length).toBe(hgt * (1 + 3 * w));
    // Filter bytes are 0; the picture is not blank: the centre is the mesh, the corner the white background.
    for (let y = 0; y < hgt; y++) expect(raw[y * (1 + 3 * w)]).toBe(0);
    const px = (x: number, y: number): number[] => [
      ...raw.subarray(y * (1 + 3 * w) + 1 + 3 * x, y * (1 + 3 * w) + 4 + 3 * x),
    ];
    expect(px(0, 0)).toEqual([255, 255, 255]);
    expect(px(100, 100)).not.toEqual([255, 255, 255]);
    // Flat and Phong pictures of the same mesh differ (the picture shows what the question asks about).
    const other = {
      ...ex,
      figure: { ...ex.figure!, mode: ex.figure!.mode === 'flat' ? ('phong' as const) : ('flat' as const) },
    };
    expect(toMoodleXml([other], 'de', 'x')).not.toBe(xml);
  });

  it('asks for decimals where the app accepts fractions (Moodle NUMERICAL takes decimals only)', () => {
    const ex = exerciseType('scanline-aet')!.generate(3, 2);
    expect(ex.question.en).toContain('fractions');
    const en = toMoodleXml([ex], 'en', 'x');
    const de = toMoodleXml([ex], 'de', 'x');
    expect(en).not.toMatch(/fractions[^<]*accepted/);
    expect(en).toContain('(as a decimal)');
    expect(en).toContain('Enter numbers as decimals');
    expect(de).not.toMatch(/Brüche[^<]*erlaubt/);
    expect(de).toContain('(als Dezimalzahl)');
  });

  it('numerical blanks carry the expected value and tolerance', () => {
    const ex = EXERCISE_TYPES.find((t) => t.id === 'texture-perspective')!.generate(1, 1);
    expect(toMoodleXml([ex], 'en', 'x')).toContain('{1:NUMERICAL:=0.25:0.005}');
  });
});
