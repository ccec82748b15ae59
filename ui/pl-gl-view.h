/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-gl-view.h: the 3D walkthrough view, a GtkGLArea drawing with the shared
 * renderer exactly the visible set the chosen culler finds for each frame.
 *
 * It renders only when something changed: a move, an edit, a resize, a new
 * method. Walking (W A S D, arrows) and the tour run from the frame clock
 * only while a key is held or the tour plays. Clicks act through the
 * window's actions: a double click on a door activates win.toggle-door, a
 * click on a wall with the door or window tool activates win.cut-opening,
 * a click on furniture selects it. */
#pragma once

#include <gtk/gtk.h>

#include "pl-document.h"
#include "pl-cull.h"
#include "pl-renderer.h"

G_BEGIN_DECLS

#define PL_TYPE_GL_VIEW (pl_gl_view_get_type ())
G_DECLARE_FINAL_TYPE (PlGlView, pl_gl_view, PL, GL_VIEW, GtkGLArea)

/* What one rendered frame did; handed to "frame" handlers (emitted just
 * after the paint, once per rendered frame, in order). */
typedef struct {
  PlCullMethod  method;
  PlCullStats   cull;         /* the culler's statistics (triangles_drawn filled) */
  PlRenderStats render;
  guint64       cpu_ns;       /* cull plus draw submission on the CPU */
  guint64       finish_ns;    /* benchmark mode: glFinish() after the draw; 0 otherwise */
  double        interval_ms;  /* since the previous frame; 0 for the first */
  gint          tour_frame;   /* the tour frame shown, -1 when walking */
  guint         storey;
  guint         serial;       /* pl_gl_view_get_frame_count() once this frame was drawn */
  gint64        end_us;       /* monotonic time the frame's GL work was submitted (finished, in benchmark mode) */
} PlGlFrame;

GtkWidget          *pl_gl_view_new            (void);
void                pl_gl_view_set_document   (PlGlView *view, PlDocument *doc);
PlDocument         *pl_gl_view_get_document   (PlGlView *view);

void                pl_gl_view_set_method     (PlGlView *view, PlCullMethod method);
PlCullMethod        pl_gl_view_get_method     (PlGlView *view);
void                pl_gl_view_set_lighting   (PlGlView *view, PlLightingPath lighting);
void                pl_gl_view_set_illumination (PlGlView *view, gboolean textures);
/* "select", "door" or "window": what a click in the view does. */
void                pl_gl_view_set_tool       (PlGlView *view, const char *tool);

/* The camera as the culler sees it (aspect from the current size). */
void                pl_gl_view_get_view       (PlGlView *view, PlView *out);
/* Puts the viewer at eye (its storey found from the height) looking along
 * yaw/pitch. FALSE when the eye is in no cell. */
gboolean            pl_gl_view_set_camera     (PlGlView *view, PlVec3 eye, double yaw, double pitch);
/* Back to the start of the tour (or the middle of the first cell). */
void                pl_gl_view_reset_camera   (PlGlView *view);
/* Walks the viewer by (forward, right) metres as the keys would. */
gboolean            pl_gl_view_walk           (PlGlView *view, double forward, double right);

gboolean            pl_gl_view_get_playing    (PlGlView *view);
/* Starts or stops the tour; FALSE when there is no tour to play. */
gboolean            pl_gl_view_set_playing    (PlGlView *view, gboolean playing);
/* How many times faster than real time the tour plays (1 by default;
 * values <= 0 mean 1). Takes effect from the next frame. */
void                pl_gl_view_set_tour_speed (PlGlView *view, double speed);

/* The set drawn in the last frame (NULL before the first) and its frame. */
const PlVisibleSet *pl_gl_view_get_visible_set (PlGlView *view);
const PlGlFrame    *pl_gl_view_get_last_frame (PlGlView *view);
/* Frames rendered so far (tests wait on it). */
guint               pl_gl_view_get_frame_count (PlGlView *view);
/* Benchmark mode: every frame waits for the GL to finish (glFinish) and
 * reports that time as finish_ns, so a frame's GPU work is measured with it.
 * Off by default: a normal frame never waits. */
void                pl_gl_view_set_benchmark  (PlGlView *view, gboolean benchmark);
/* In a window GTK draws with its cairo renderer, the view reads each frame
 * back and hands GTK that image (TRUE, the default), which GTK 4.8 paints
 * far faster than it converts the area's own GL texture; FALSE hands over
 * the texture as a plain GtkGLArea does (tests compare the two). No effect
 * with GTK's GL renderer. */
void                pl_gl_view_set_read_back  (PlGlView *view, gboolean allowed);
/* GL_RENDERER of the view's context ("llvmpipe (LLVM 15.0.6, 256 bits)"),
 * NULL before it is realized. */
const char         *pl_gl_view_get_gl_renderer (PlGlView *view);
/* The ray through widget point (x, y): eye and direction in world space. */
void                pl_gl_view_ray            (PlGlView *view, double x, double y, PlVec3 *eye, PlVec3 *dir);

G_END_DECLS
