// The practice widgets' progress, read and written through the app's guarded storage.
import { storage } from '../../services/storage';
import { EXERCISE_IDS } from '../../quiz';
import { emptyProgress, validateProgress, type Progress } from '../../quiz/progress';

const KEY = 'progress';

export function loadProgress(): Progress {
  return storage.get<Progress>(KEY, (raw) => validateProgress(raw, EXERCISE_IDS), emptyProgress());
}

export function saveProgress(p: Progress): void {
  storage.set(KEY, p);
}
