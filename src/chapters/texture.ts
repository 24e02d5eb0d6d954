// The textures chapter's widgets (loaded lazily).
import { textureMagnify } from '../widgets/texture-magnify/view';
import { textureMinify } from '../widgets/texture-minify/view';
import { textureMipmap } from '../widgets/texture-mipmap/view';
import { textureParam } from '../widgets/texture-param/view';
import { texturePerspective } from '../widgets/texture-perspective/view';
import type { WidgetDef } from '../widgets/types';

export const widgets: Readonly<Record<string, WidgetDef>> = {
  param: textureParam,
  magnify: textureMagnify,
  minify: textureMinify,
  perspective: texturePerspective,
  mipmap: textureMipmap,
};
