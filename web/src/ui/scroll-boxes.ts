// The boxes that scroll sideways on a narrow screen (a block formula, a matrix, a wide table or figure: what cannot
// wrap, styles.css) are reachable by keyboard while they scroll: a scroll box with nothing focusable inside
// cannot be scrolled without a pointer (WCAG 2.1.1; axe-core's scrollable-region-focusable). A box that
// fits gets no tab stop, so a wide screen's tab order is not lengthened by formulas that need no scrolling.

/** The boxes styles.css lets scroll sideways. */
export const SCROLL_BOXES = '.formula, .table-box, .table-scroll, figure';

/** Gives `box` a tab stop while its content is wider than it, and takes it away when it fits again. */
function update(box: HTMLElement): void {
  const scrolls = box.scrollWidth > box.clientWidth + 1;
  if (scrolls && box.tabIndex !== 0) box.tabIndex = 0;
  else if (!scrolls && box.hasAttribute('tabindex')) box.removeAttribute('tabindex');
}

/**
 * Keeps every scroll box under `root` reachable by keyboard while it scrolls: each box present now or added
 * later is watched for size changes (the window resized, the math font loaded, new numbers).
 */
export function keepScrollBoxesFocusable(root: HTMLElement): void {
  const sizes = new ResizeObserver((entries) => {
    for (const e of entries) update(e.target as HTMLElement);
  });
  const watch = (node: Node) => {
    if (!(node instanceof HTMLElement)) return;
    if (node.matches(SCROLL_BOXES)) sizes.observe(node);
    for (const box of node.querySelectorAll<HTMLElement>(SCROLL_BOXES)) sizes.observe(box);
  };
  watch(root);
  new MutationObserver((records) => {
    for (const r of records) {
      for (const n of r.addedNodes) watch(n);
      // New content in a box (a formula's numbers rewritten) can make it wider without resizing it.
      const at = r.target instanceof HTMLElement ? r.target : r.target.parentElement;
      const box = at?.closest<HTMLElement>(SCROLL_BOXES);
      if (box) update(box);
    }
  }).observe(root, { childList: true, subtree: true, characterData: true });
}
