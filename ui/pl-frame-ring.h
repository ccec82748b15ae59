/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-frame-ring.h: images that a widget hands GTK anew on every frame (the
 * plan view's picture, the 3D view read back for a window GTK draws in
 * software), without allocating one each frame and in the node that costs
 * least for the window's renderer.
 *
 * A ring keeps three ARGB32 image surfaces of one size and lends them in
 * turn: the one drawn now, the one GTK shows, and the one GTK may still
 * hold from the frame before. A fresh buffer per frame would cost a page
 * fault per page on top of the drawing.
 *
 * GTK 4.8's GL renderer takes an image best as a texture (uploaded once).
 * Its cairo renderer converts every texture it draws, pixel by pixel,
 * through floats — more than a frame's budget for a 1280×720 view — so
 * there the image goes into a cairo node, which it paints as it is. */
#pragma once

#include <gtk/gtk.h>

G_BEGIN_DECLS

typedef struct _PlFrameRing PlFrameRing;

PlFrameRing     *pl_frame_ring_new     (void);
void             pl_frame_ring_free    (PlFrameRing *ring);

/* The next image to draw into: `width` × `height` logical pixels at
 * `scale` device pixels each (cairo device scale). Borrowed, valid until
 * the next call; its content is whatever its last use left, so the caller
 * paints every pixel. Writing its data directly: cairo_surface_flush()
 * before, cairo_surface_mark_dirty() after. */
cairo_surface_t *pl_frame_ring_next    (PlFrameRing *ring, int width, int height, int scale);

/* Appends `image` (from pl_frame_ring_next(), finished) to `snapshot` at
 * `bounds` (logical pixels, the image's size): as a texture, or as a cairo
 * node when `software` (the window's renderer is GTK's cairo renderer). */
void             pl_frame_ring_append  (cairo_surface_t *image, GtkSnapshot *snapshot, const graphene_rect_t *bounds,
                                        gboolean software);

/* TRUE when `widget`'s window is drawn by GTK's cairo renderer. */
gboolean         pl_widget_drawn_in_software (GtkWidget *widget);

G_END_DECLS
