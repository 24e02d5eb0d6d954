export function findChromium(): { path: string; source: string } | null;
