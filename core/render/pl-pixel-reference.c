/* SPDX-License-Identifier: GPL-3.0-or-later */
#define G_LOG_DOMAIN "portolan-render"
#include "config.h"

#include "pl-egl.h"
#include "pl-id-pass.h"

/* The pixel judge of `portolan-tool verify --pixel`: context, renderer and
 * ID pass bundled, plus the conversion into the 2D reference's result so
 * both judges share one checker. */

struct _PlPixelReference {
  PlEglContext *ctx;
  PlRenderer   *renderer;
  PlIdPass     *pass;
  guint         width, height;
  PlIdResult    result;
};

PlPixelReference *
pl_pixel_reference_new (const PlScene *scene, const PlModel *model, guint width, guint height,
                        GError **error)
{
  g_autoptr (PlEglContext) ctx = pl_egl_context_new (error);
  if (ctx == NULL)
    return NULL;
  PlRenderOptions opt;
  pl_render_options_init (&opt);
  opt.shadow_maps = opt.floor_reflection = FALSE;
  g_autoptr (PlRenderer) renderer = pl_renderer_new (scene, model, &opt, error);
  if (renderer == NULL)
    return NULL;
  g_autoptr (PlIdPass) pass = pl_id_pass_new (renderer, error);
  if (pass == NULL)
    return NULL;

  PlPixelReference *pr = g_new0 (PlPixelReference, 1);
  pr->width = width;
  pr->height = height;
  pl_id_result_init (&pr->result, model);
  /* One run at the final size allocates the target, so a size the driver
   * refuses is reported now rather than in the middle of a verification. */
  PlView probe = { .eye = { 0, 0, 1 }, .fov = 1, .aspect = (double) width / MAX (height, 1u),
                   .near = 0.05, .far = 10 };
  if (!pl_id_pass_run (pass, &probe, width, height, &pr->result, error))
    {
      pl_id_result_clear (&pr->result);
      g_free (pr);
      return NULL;
    }
  pr->pass = g_steal_pointer (&pass);
  pr->renderer = g_steal_pointer (&renderer);
  pr->ctx = g_steal_pointer (&ctx);
  return pr;
}

void
pl_pixel_reference_free (PlPixelReference *pr)
{
  if (pr == NULL)
    return;
  pl_id_result_clear (&pr->result);
  pl_id_pass_free (pr->pass);
  pl_renderer_free (pr->renderer);
  pl_egl_context_free (pr->ctx);
  g_free (pr);
}

const PlIdResult *
pl_pixel_reference_run (PlPixelReference *pr, const PlView *view, GError **error)
{
  if (!pl_id_pass_run (pr->pass, view, pr->width, pr->height, &pr->result, error))
    return NULL;
  return &pr->result;
}

PlRenderer *
pl_pixel_reference_get_renderer (PlPixelReference *pr)
{
  return pr->renderer;
}

static void
copy_bits (PlBitset *dst, const PlBitset *src)
{
  pl_bitset_reset (dst);
  guint n = MIN (pl_bitset_words_for (dst->n_bits), pl_bitset_words_for (src->n_bits));
  memcpy (dst->words, src->words, n * sizeof (guint64));
}

void
pl_id_result_to_reference (const PlIdResult *truth, PlReferenceResult *out)
{
  copy_bits (&out->cells, &truth->cells);
  copy_bits (&out->objects, &truth->objects);
  copy_bits (&out->doors, &truth->doors);
  copy_bits (&out->triangle_bits, &truth->triangles);
  out->triangles.n = 0;
  guint words = pl_bitset_words_for (truth->triangles.n_bits);
  for (guint w = 0; w < words; w++)
    for (guint64 bits = truth->triangles.words[w]; bits != 0; bits &= bits - 1)
      PL_ARRAY_APPEND (out->triangles, w * 64 + (guint32) __builtin_ctzll (bits));
  out->n_objects = truth->n_objects;
  out->n_pieces = 0;
}
