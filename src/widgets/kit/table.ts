// A data table for traces (Bresenham steps, ET/AET rows): header cells, typed rows, one highlighted row.
import { h, replace } from './dom';

export interface Column<R> {
  header: () => string;
  cell: (row: R, index: number) => string;
  /** Right-align numbers. */
  numeric?: boolean;
}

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
    this.caption = h('caption', {}, caption);
    this.head = h('thead');
    this.body = h('tbody');
    this.table = h('table', { class: 'data' }, this.caption, this.head, this.body);
    // The wrapper scrolls long traces; it is focusable so keyboard users can scroll it too.
    this.el = h(
      'div',
      { class: 'table-wrap', tabindex: 0, role: 'region', 'aria-label': caption },
      this.table,
    );
  }

  setCaption(text: string): void {
    this.caption.textContent = text;
    this.el.setAttribute('aria-label', text);
  }

  /** Rebuilds the rows; `current` marks one row (aria-current) and scrolls it into view. */
  render(rows: readonly R[], current = -1): void {
    replace(this.head, h('tr', {}, ...this.columns.map((c) => h('th', { scope: 'col' }, c.header()))));
    const trs = rows.map((r, i) =>
      h(
        'tr',
        { class: i === current ? 'current' : undefined, 'aria-current': i === current ? 'step' : undefined },
        ...this.columns.map((c) => h('td', { class: c.numeric === true ? 'num' : undefined }, c.cell(r, i))),
      ),
    );
    replace(this.body, ...trs);
    const cur = trs[current];
    if (cur !== undefined && typeof cur.scrollIntoView === 'function')
      cur.scrollIntoView({ block: 'nearest' });
  }
}
