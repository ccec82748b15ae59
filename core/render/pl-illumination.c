/* SPDX-License-Identifier: GPL-3.0-or-later */
#define G_LOG_DOMAIN "portolan-render"
#include "config.h"

#include <math.h>
#include <string.h>

#include "pl-render-private.h"

/* Illumination textures (paper §3.1), generated in code: the GL side.
 *
 * The wall shadow maps are one atlas texture baked on the CPU
 * (pl-lightmap.c) and applied by the scene pass itself: one fetch per pixel
 * in the PL_LIGHTMAP variant of scene.frag.glsl, no extra geometry, no
 * transcendental per pixel. The floor reflection map (pl-reflection.c) is
 * the one extra pass: a few quads that move with the eye. */

struct _PlIllumination {
  PlLightmap lightmap;
  gboolean   has_lightmap;
  GLuint     lightmap_tex;
  PlReflection *reflection;   /* floor reflection map, pl-reflection.c */
};

/* A clamped 2D texture of one 8-bit-per-channel level, `mipmapped` or not
 * (then a single level: equal min and mag filters let llvmpipe sample it
 * without computing a level of detail, the cheapest fetch it has). */
static GLuint
texture_new (GLint internal, GLenum format, guint width, guint height, GLint align, const guint8 *texels,
             gboolean mipmapped)
{
  GLuint tex = 0;
  GLint prev_align = 4;
  glGetIntegerv (GL_UNPACK_ALIGNMENT, &prev_align);
  glGenTextures (1, &tex);
  glBindTexture (GL_TEXTURE_2D, tex);
  glPixelStorei (GL_UNPACK_ALIGNMENT, align);
  glTexImage2D (GL_TEXTURE_2D, 0, internal, (GLsizei) width, (GLsizei) height, 0, format, GL_UNSIGNED_BYTE, texels);
  glPixelStorei (GL_UNPACK_ALIGNMENT, prev_align);
  if (mipmapped)
    glGenerateMipmap (GL_TEXTURE_2D);
  else
    glTexParameteri (GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
  glTexParameteri (GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, mipmapped ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
  glTexParameteri (GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri (GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri (GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glBindTexture (GL_TEXTURE_2D, 0);
  return tex;
}

/* An R8 texture, mipmapped, clamped: the reflection map. */
GLuint
pl_illumination_texture_new (const guint8 *texels, guint size)
{
  return texture_new (GL_R8, GL_RED, size, size, 1, texels, TRUE);
}

/* The atlas: RGBA8 (llvmpipe's fast bilinear path: R8 with swizzles
 * measured slower), bilinear, no mipmaps: the shadows are smooth at texel
 * scale, so minification aliasing is invisible. */
static GLuint
lightmap_texture_new (const PlLightmap *lm)
{
  return texture_new (GL_RGBA8, GL_RGBA, lm->width, lm->height, 4, lm->texels, FALSE);
}

/* Each creation bakes afresh: the renderer makes a new PlIllumination
 * whenever lights, range or the effects change, and re-uploads its per-vertex
 * atlas coordinates then (a full rebake is cheap: docs/benchmarks.md). */
PlIllumination *
pl_illumination_new (const PlScene *scene, const PlModel *model, const PlRenderOptions *opt, GError **error)
{
  PlIllumination *il = g_new0 (PlIllumination, 1);
  gint64 t0 = g_get_monotonic_time ();
  if (opt->shadow_maps && pl_lightmap_bake (&il->lightmap, scene, model, opt->light_range))
    {
      gint64 t1 = g_get_monotonic_time ();
      il->has_lightmap = TRUE;
      il->lightmap_tex = lightmap_texture_new (&il->lightmap);
      const PlLightmap *lm = &il->lightmap;
      g_debug ("wall shadow atlas: %u charts, %u shaded triangles, %ux%u texels of at most %.3f m, "
               "baked in %.1f ms, uploaded in %.1f ms", lm->n_charts, lm->n_shaded_triangles, lm->width,
               lm->height, lm->texel_size, (t1 - t0) / 1000.0, (g_get_monotonic_time () - t1) / 1000.0);
    }
  if (opt->floor_reflection)
    {
      il->reflection = pl_reflection_new (scene, model, opt->light_range, error);
      if (il->reflection == NULL)
        {
          pl_illumination_free (il);
          return NULL;
        }
    }
  return il;
}

void
pl_illumination_free (PlIllumination *il)
{
  if (il == NULL)
    return;
  if (il->lightmap_tex != 0)
    glDeleteTextures (1, &il->lightmap_tex);
  pl_lightmap_clear (&il->lightmap);
  g_clear_pointer (&il->reflection, pl_reflection_free);
  g_free (il);
}

const PlLightmap *
pl_illumination_lightmap (const PlIllumination *il, GLuint *texture)
{
  if (il == NULL || !il->has_lightmap)
    return NULL;
  if (texture != NULL)
    *texture = il->lightmap_tex;
  return &il->lightmap;
}

void
pl_illumination_draw (PlIllumination *il, const PlRenderOptions *opt, const PlView *view,
                      const float view_proj[16], const PlBitset *drawn, PlRenderStats *stats)
{
  if (!opt->floor_reflection || il->reflection == NULL)
    return;
  glEnable (GL_BLEND);
  glDepthMask (GL_FALSE);
  glDepthFunc (GL_LEQUAL);
  pl_reflection_draw (il->reflection, view, view_proj, drawn, stats);
  glBindTexture (GL_TEXTURE_2D, 0);
  glBlendFunc (GL_ONE, GL_ZERO);
  glDepthFunc (GL_LESS);
  glDepthMask (GL_TRUE);
  glDisable (GL_BLEND);
}
