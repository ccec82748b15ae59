/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-frame-ring.c: per-frame images in a ring of three (pl-frame-ring.h). */
#define G_LOG_DOMAIN "pl-frame-ring"
#include "config.h"

#include "pl-frame-ring.h"

#define RING 3

struct _PlFrameRing {
  cairo_surface_t *image[RING];
  guint            next;
};

PlFrameRing *
pl_frame_ring_new (void)
{
  return g_new0 (PlFrameRing, 1);
}

void
pl_frame_ring_free (PlFrameRing *ring)
{
  if (ring == NULL)
    return;
  for (guint i = 0; i < RING; i++)
    g_clear_pointer (&ring->image[i], cairo_surface_destroy);
  g_free (ring);
}

cairo_surface_t *
pl_frame_ring_next (PlFrameRing *ring, int width, int height, int scale)
{
  g_return_val_if_fail (width > 0 && height > 0 && scale > 0, NULL);
  cairo_surface_t **slot = &ring->image[ring->next];
  ring->next = (ring->next + 1) % RING;
  if (*slot == NULL || cairo_image_surface_get_width (*slot) != width * scale ||
      cairo_image_surface_get_height (*slot) != height * scale)
    {
      g_clear_pointer (slot, cairo_surface_destroy);
      *slot = cairo_image_surface_create (CAIRO_FORMAT_ARGB32, width * scale, height * scale);
      cairo_surface_set_device_scale (*slot, scale, scale);
    }
  return *slot;
}

void
pl_frame_ring_append (cairo_surface_t *image, GtkSnapshot *snapshot, const graphene_rect_t *bounds,
                      gboolean software)
{
  cairo_surface_flush (image);
  if (software)
    {
      /* The node records the image by reference (a copy-on-write snapshot):
       * nothing is copied unless the image is drawn on with cairo while the
       * node lives, and the ring hands it out again only two frames on. */
      cairo_t *cr = gtk_snapshot_append_cairo (snapshot, bounds);
      cairo_set_source_surface (cr, image, bounds->origin.x, bounds->origin.y);
      cairo_paint (cr);
      cairo_destroy (cr);
      return;
    }
  /* Cairo's ARGB32 is GDK_MEMORY_DEFAULT (premultiplied, native order); the
   * texture holds the image until GTK drops it. */
  int stride = cairo_image_surface_get_stride (image);
  int h = cairo_image_surface_get_height (image);
  GBytes *bytes = g_bytes_new_with_free_func (cairo_image_surface_get_data (image), (gsize) stride * h,
                                              (GDestroyNotify) cairo_surface_destroy, cairo_surface_reference (image));
  GdkTexture *texture = gdk_memory_texture_new (cairo_image_surface_get_width (image), h, GDK_MEMORY_DEFAULT, bytes,
                                                (gsize) stride);
  gtk_snapshot_append_texture (snapshot, texture, bounds);
  g_object_unref (texture);
  g_bytes_unref (bytes);
}

gboolean
pl_widget_drawn_in_software (GtkWidget *widget)
{
  GtkNative *native = gtk_widget_get_native (widget);
  GskRenderer *renderer = native ? gtk_native_get_renderer (native) : NULL;
  return renderer != NULL && GSK_IS_CAIRO_RENDERER (renderer);
}
