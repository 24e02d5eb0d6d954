// Presenter keys for the stepping widgets: a state with a frame cursor `s` and a `seek` action (pure, no DOM).

/** →/← seek one frame forward or back, Home seeks frame 0; the model's reducer clamps the cursor. */
export const seekPresenter = {
  step: (state: { readonly s: number }, d: 1 | -1): { type: 'seek'; to: number } => ({
    type: 'seek',
    to: state.s + d,
  }),
  reset: (): { type: 'seek'; to: number } => ({ type: 'seek', to: 0 }),
  start: (): { type: 'seek'; to: number } => ({ type: 'seek', to: 0 }),
};
