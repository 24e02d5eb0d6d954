// A data table for traces (Bresenham steps, ET/AET rows): header cells, typed rows, one highlighted row.
import { h, replace } from './dom';
import { rich, spoken } from './richtext';

interface Column<R> {
  header: () => string;
  cell: (row: R, index: number) => string;
  /** Right-align numbers. */
  numeric?: boolean;
  /**
   * Vectors such as "(x, y, z, w)": each stays on one line (a cell with several holds one per line, split at
   * "\n"), in tabular figures, so that a 4-vector is never broken after a comma.
   */
  vector?: boolean;
  /** Header and cells carry _{…}/^{…} marks (kit/richtext): shown as real sub- and superscripts. */
  rich?: boolean;
}

const cellClass = (c: { numeric?: boolean; vector?: boolean }): string | undefined =>
  c.vector === true ? 'vec' : c.numeric === true ? 'num' : undefined;

const text = (c: { rich?: boolean }, s: string): (string | Node)[] => (c.rich === true ? rich(s) : [s]);

export class DataTable<R> {
  readonly el: HTMLElement;
  private readonly table: HTMLTableElement;
  private readonly caption: HTMLTableCaptionElement;
  private readonly head: HTMLTableSectionElement;
  private readonly body: HTMLTableSectionElement;

  constructor(
    private readonly columns: ReadonlyArray<Column<R>>,
    caption: string,
  ) {
    this.caption = h('caption', {}, ...rich(caption));
    this.head = h('thead');
    this.body = h('tbody');
    this.table = h('table', { class: 'data' }, this.caption, this.head, this.body);
    // The wrapper scrolls long traces; it is focusable so keyboard users can scroll it too.
    this.el = h(
      'div',
      { class: 'table-wrap', tabindex: 0, role: 'region', 'aria-label': spoken(caption) },
      this.table,
    );
  }

  /** The caption, its _{…}/^{…} marks as real sub- and superscripts (the region's name reads them spoken). */
  setCaption(caption: string): void {
    replace(this.caption, ...rich(caption));
    this.el.setAttribute('aria-label', spoken(caption));
  }

  /** Rebuilds the rows; `current` marks one row (aria-current) and scrolls it into view. */
  render(rows: readonly R[], current = -1): void {
    replace(
      this.head,
      h('tr', {}, ...this.columns.map((c) => h('th', { scope: 'col' }, ...text(c, c.header())))),
    );
    const trs = rows.map((r, i) =>
      h(
        'tr',
        { class: i === current ? 'current' : undefined, 'aria-current': i === current ? 'step' : undefined },
        ...this.columns.map((c) => h('td', { class: cellClass(c) }, ...text(c, c.cell(r, i)))),
      ),
    );
    replace(this.body, ...trs);
    const cur = trs[current];
    if (cur !== undefined) scrollWithin(this.el, cur);
  }
}

/**
 * Scrolls `box` (and only it: never the page or a column around it) so that `row` is inside it. A stepping
 * lecturer's picture must stay where it is while the current row of a long trace follows the step.
 */
function scrollWithin(box: HTMLElement, row: HTMLElement): void {
  if (box.clientHeight === 0 || box.scrollHeight <= box.clientHeight) return;
  const r = row.getBoundingClientRect();
  const b = box.getBoundingClientRect();
  const top = r.top - b.top + box.scrollTop;
  const bottom = r.bottom - b.top + box.scrollTop;
  if (top < box.scrollTop) box.scrollTop = top;
  else if (bottom > box.scrollTop + box.clientHeight) box.scrollTop = bottom - box.clientHeight;
}
