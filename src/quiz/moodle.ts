// Moodle XML export: every exercise becomes a Cloze ("embedded answers") question with one blank per field and
// the worked solution as general feedback; it imports into Moodle's question bank. An exercise's picture is rendered
// by the app's renderer at export time and embedded as a PNG file of the question.
import { renderShadingPicture } from '../render/figure';
import { base64, encodePng } from '../render/png';
import { expectedText } from './check';
import { richHtml } from './subscripts';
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

/** Side of an exported picture in pixels (stored PNG: about 3 bytes per pixel before base64). */
const PICTURE_SIZE = 200;

/** The question's picture as a PNG file: a name unique in the export and the base64 data. */
function pictureFile(ex: Exercise, index: number): { name: string; data: string } | null {
  if (ex.figure === undefined) return null;
  const fb = renderShadingPicture(ex.figure, PICTURE_SIZE);
  return {
    name: `figure-${index + 1}-${ex.seed}.png`,
    data: base64(encodePng(fb.width, fb.height, fb.bytes)),
  };
}

/** Moodle's NUMERICAL blanks take decimals only: the app's "fractions accepted" becomes "as a decimal". */
function decimalsOnly(text: string, lang: Lang): string {
  const say = lang === 'de' ? '(als Dezimalzahl)' : '(as a decimal)';
  return text.replace(/\((?:Brüche[^()]*(?:erlaubt|akzeptiert)|fractions[^()]*accepted)\)/g, say);
}

function questionXml(ex: Exercise, index: number, lang: Lang): string {
  const tr = (b: { de: string; en: string }): string => decimalsOnly(lang === 'de' ? b.de : b.en, lang);
  // Moodle's question text is HTML: "k_a", "x_inters" become real subscripts there too.
  const html = (b: { de: string; en: string }): string => richHtml(tr(b), xmlEscape);
  const rows = ex.fields.map((f) => `<p>${html(f.label)}: ${blank(f, lang)}</p>`).join('\n');
  const decimalNote = ex.fields.some((f) => f.kind === 'number' && f.fraction === true)
    ? `<p><em>${xmlEscape(lang === 'de' ? 'Zahlen als Dezimalzahl eingeben (z. B. −0.5 statt −1/2).' : 'Enter numbers as decimals (e.g. −0.5, not −1/2).')}</em></p>`
    : '';
  const pixelNote = ex.fields.some((f) => f.kind === 'pixels')
    ? `<p><em>${xmlEscape(lang === 'de' ? 'Pixel genau in der Form (x,y) (x,y) … in der Reihenfolge des Algorithmus.' : 'Pixels exactly as (x,y) (x,y) … in the order of the algorithm.')}</em></p>`
    : '';
  const pic = pictureFile(ex, index);
  const alt =
    lang === 'de' ? 'Bild zur Aufgabe: ein schattiertes Netz' : 'Picture for the exercise: a shaded mesh';
  const img =
    pic === null
      ? ''
      : `<p><img src="@@PLUGINFILE@@/${pic.name}" alt="${xmlEscape(alt)}" width="${PICTURE_SIZE}" height="${PICTURE_SIZE}"></p>\n`;
  const text = `<p>${html(ex.question)}</p>\n${img}${decimalNote}${pixelNote}${rows}`;
  const file = pic === null ? '' : `<file name="${pic.name}" path="/" encoding="base64">${pic.data}</file>`;
  // Numbered as the app numbers the steps (a set-up may be step 0).
  const feedback = `<ol start="${ex.firstStep ?? 1}">${ex.solution.map((s) => `<li>${html(s.text)}</li>`).join('')}</ol>`;
  const name = `${tr(ex.title)} – ${ex.type} #${ex.seed} (${lang === 'de' ? 'Stufe' : 'level'} ${ex.level})`;
  return [
    `  <question type="cloze">`,
    `    <name><text>${xmlEscape(`${index + 1}. ${name}`)}</text></name>`,
    `    <questiontext format="html"><text>${cdata(text)}</text>${file}</questiontext>`,
    `    <generalfeedback format="html"><text>${cdata(feedback)}</text></generalfeedback>`,
    `    <penalty>0.3333333</penalty>`,
    `    <hidden>0</hidden>`,
    `    <idnumber>${xmlEscape(`${ex.type}-${ex.level}-${ex.seed}`)}</idnumber>`,
    `  </question>`,
  ].join('\n');
}

/** The whole quiz file, with a category named after the set; every exercise, pictures embedded. */
export function toMoodleXml(exercises: readonly Exercise[], lang: Lang, category: string): string {
  return [
    '<?xml version="1.0" encoding="UTF-8"?>',
    '<quiz>',
    '  <question type="category">',
    `    <category><text>${xmlEscape(`$course$/${category}`)}</text></category>`,
    '  </question>',
    ...exercises.map((ex, i) => questionXml(ex, i, lang)),
    '</quiz>',
    '',
  ].join('\n');
}
