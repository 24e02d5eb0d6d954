import { describe, expect, it } from 'vitest';
import { EXERCISE_TYPES, type Level } from '../../src/quiz';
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
      expect(questions.length).toBe(exercises.filter((e) => e.figure === undefined).length);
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

  it('numerical blanks carry the expected value and tolerance', () => {
    const ex = EXERCISE_TYPES.find((t) => t.id === 'texture-perspective')!.generate(1, 1);
    expect(toMoodleXml([ex], 'en', 'x')).toContain('{1:NUMERICAL:=0.25:0.005}');
  });
});
