/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-gl-view-readback.c: the 3D view in a window that GTK draws in
 * software (its cairo renderer, pl-application.c chooses it on a software
 * GL).
 *
 * A GtkGLArea hands GTK a GL texture; the cairo renderer downloads it on
 * every frame through GDK's generic pixel conversion, which on a 1280×720
 * view costs more than rendering the frame. Here the view reads its frame
 * back itself, right after rendering it, in the layout cairo uses (BGRA,
 * premultiplied, top row first) — a plain copy on Mesa's software GL — and
 * shows that image instead. With the GL renderer nothing of this runs. */
#define G_LOG_DOMAIN "pl-gl-view"
#include "config.h"

#include <string.h>
#include <epoxy/gl.h>

#include "pl-gl-view-private.h"

#ifndef GL_PACK_INVERT_MESA
#define GL_PACK_INVERT_MESA 0x8758
#endif

gboolean
_pl_gl_view_window_is_software (PlGlView *self)
{
  return pl_widget_drawn_in_software (GTK_WIDGET (self));
}

/* Mirrors the rows of a `height` × `stride` image (glReadPixels gives the
 * bottom row first). */
static void
flip_rows (guint8 *data, int height, int stride)
{
  g_autofree guint8 *row = g_malloc ((gsize) stride);
  for (int top = 0, bottom = height - 1; top < bottom; top++, bottom--)
    {
      memcpy (row, data + (gsize) top * stride, (gsize) stride);
      memcpy (data + (gsize) top * stride, data + (gsize) bottom * stride, (gsize) stride);
      memcpy (data + (gsize) bottom * stride, row, (gsize) stride);
    }
}

void
_pl_gl_view_read_back (PlGlView *self, int width, int height)
{
  if (self->readback_ring == NULL)
    self->readback_ring = pl_frame_ring_new ();
  /* The renderer may have left another framebuffer bound. */
  gtk_gl_area_attach_buffers (GTK_GL_AREA (self));
  /* The image is taken as premultiplied, as GTK takes the area's own
   * texture: the view clears to an opaque colour and draws over it, so its
   * alpha is 1 wherever nothing translucent was blended. Device pixels:
   * the image is shown at the widget's logical size. */
  int scale = MAX (gtk_widget_get_scale_factor (GTK_WIDGET (self)), 1);
  cairo_surface_t *image = pl_frame_ring_next (self->readback_ring, MAX (width / scale, 1), MAX (height / scale, 1),
                                               scale);
  int stride = cairo_image_surface_get_stride (image);
  int rows = MIN (height, cairo_image_surface_get_height (image));
  int cols = MIN (width, cairo_image_surface_get_width (image));
  guint8 *data = cairo_image_surface_get_data (image);
  cairo_surface_flush (image);
  gboolean invert = epoxy_has_gl_extension ("GL_MESA_pack_invert");
  glPixelStorei (GL_PACK_ALIGNMENT, 4);
  glPixelStorei (GL_PACK_ROW_LENGTH, stride / 4);
  if (invert)
    glPixelStorei (GL_PACK_INVERT_MESA, GL_TRUE);
  /* The bottom rows of the framebuffer are the image's last ones. */
  glReadPixels (0, invert ? height - rows : 0, cols, rows, GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV, data);
  if (invert)
    glPixelStorei (GL_PACK_INVERT_MESA, GL_FALSE);
  glPixelStorei (GL_PACK_ROW_LENGTH, 0);
  if (!invert)
    flip_rows (data, rows, stride);
  cairo_surface_mark_dirty (image);
  self->readback_image = image;
}

void
_pl_gl_view_drop_read_back (PlGlView *self)
{
  self->readback_image = NULL;
}

void
_pl_gl_view_clear_read_back (PlGlView *self)
{
  self->readback_image = NULL;
  g_clear_pointer (&self->readback_ring, pl_frame_ring_free);
}

void
pl_gl_view_set_read_back (PlGlView *self, gboolean allowed)
{
  g_return_if_fail (PL_IS_GL_VIEW (self));
  self->readback_allowed = !!allowed;
  gtk_gl_area_queue_render (GTK_GL_AREA (self));
}

gboolean
_pl_gl_view_append_read_back (PlGlView *self, GtkSnapshot *snapshot)
{
  if (self->readback_image == NULL || gtk_gl_area_get_error (GTK_GL_AREA (self)) != NULL)
    return FALSE;
  int w = gtk_widget_get_width (GTK_WIDGET (self)), h = gtk_widget_get_height (GTK_WIDGET (self));
  pl_frame_ring_append (self->readback_image, snapshot, &GRAPHENE_RECT_INIT (0, 0, w, h), TRUE);
  return TRUE;
}
