// The six orders of three layers A, B, C (first drawn first) and their labels, shared by the widgets that
// reorder three transparent layers or objects (both languages write them alike).
export const ORDERS_ABC = ['ABC', 'ACB', 'BAC', 'BCA', 'CAB', 'CBA'] as const;
export type OrderABC = (typeof ORDERS_ABC)[number];

/** Spread into a widget's catalogue (de and en) for the choice labels. */
export const ORDER_LABELS = {
  ABC: 'A, B, C',
  ACB: 'A, C, B',
  BAC: 'B, A, C',
  BCA: 'B, C, A',
  CAB: 'C, A, B',
  CBA: 'C, B, A',
} as const satisfies Record<OrderABC, string>;
