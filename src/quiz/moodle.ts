// Moodle XML export: every exercise becomes a Cloze ("embedded answers") question with one blank per field and
// the worked solution as general feedback; it imports into Moodle's question bank.
import { expectedText } from './check';
import type { Exercise, Field } from './types';
/** The two languages of the app (kept here so the quiz layer imports nothing above it). */
type Lang = 'de' | 'en';

/** Escapes text for XML character data and attribute values. */
export function xmlEscape(s: string): string {
  return s
    .replace(/&/g, '&amp;')
    .replace(/</g, '&lt;')
    .replace(/>/g, '&gt;')
    .replace(/"/g, '&quot;')
    .replace(/'/g, '&apos;');
}

/** Escapes the characters that are syntax inside a Cloze answer. */
function clozeEscape(s: string): string {
  return s.replace(/[\\}#~/"]/g, (c) => `\\${c}`);
}

/** A CDATA section that stays one even when the text contains "]]>". */
function cdata(s: string): string {
  return `<![CDATA[${s.replace(/]]>/g, ']]]]><![CDATA[>')}]]>`;
}

function blank(f: Field, lang: Lang): string {
  const tr = (b: { de: string; en: string }): string => clozeEscape(lang === 'de' ? b.de : b.en);
  switch (f.kind) {
    case 'number':
      return `{1:NUMERICAL:=${expectedText(f)}:${Math.max(f.tol, 1e-9)}}`;
    case 'choice':
      return `{1:MULTICHOICE:${f.options.map((o, i) => `${i === f.expected ? '=' : ''}${tr(o)}`).join('~')}}`;
    case 'pixels':
      return `{1:SHORTANSWER:=${clozeEscape(expectedText(f))}}`;
  }
}

function questionXml(ex: Exercise, index: number, lang: Lang): string {
  const tr = (b: { de: string; en: string }): string => (lang === 'de' ? b.de : b.en);
  const rows = ex.fields.map((f) => `<p>${xmlEscape(tr(f.label))}: ${blank(f, lang)}</p>`).join('\n');
  const pixelNote = ex.fields.some((f) => f.kind === 'pixels')
    ? `<p><em>${xmlEscape(lang === 'de' ? 'Pixel genau in der Form (x,y) (x,y) … in der Reihenfolge des Algorithmus.' : 'Pixels exactly as (x,y) (x,y) … in the order of the algorithm.')}</em></p>`
    : '';
  const html = `<p>${xmlEscape(tr(ex.question))}</p>\n${pixelNote}${rows}`;
  const feedback = `<ol>${ex.solution.map((s) => `<li>${xmlEscape(tr(s.text))}</li>`).join('')}</ol>`;
  const name = `${tr(ex.title)} – ${ex.type} #${ex.seed} (${lang === 'de' ? 'Stufe' : 'level'} ${ex.level})`;
  return [
    `  <question type="cloze">`,
    `    <name><text>${xmlEscape(`${index + 1}. ${name}`)}</text></name>`,
    `    <questiontext format="html"><text>${cdata(html)}</text></questiontext>`,
    `    <generalfeedback format="html"><text>${cdata(feedback)}</text></generalfeedback>`,
    `    <penalty>0.3333333</penalty>`,
    `    <hidden>0</hidden>`,
    `    <idnumber>${xmlEscape(`${ex.type}-${ex.level}-${ex.seed}`)}</idnumber>`,
    `  </question>`,
  ].join('\n');
}

/**
 * The whole quiz file, with a category named after the set. Exercises with a picture are left out: the picture
 * is drawn by the app's renderer, which this pure module does not have.
 */
export function toMoodleXml(exercises: readonly Exercise[], lang: Lang, category: string): string {
  const plain = exercises.filter((ex) => ex.figure === undefined);
  return [
    '<?xml version="1.0" encoding="UTF-8"?>',
    '<quiz>',
    '  <question type="category">',
    `    <category><text>${xmlEscape(`$course$/${category}`)}</text></category>`,
    '  </question>',
    ...plain.map((ex, i) => questionXml(ex, i, lang)),
    '</quiz>',
    '',
  ].join('\n');
}
