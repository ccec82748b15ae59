/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-gl-view-private.h: the 3D view's struct, shared by pl-gl-view.c (the
 * object, the document, GL) and pl-gl-view-input.c (camera, input, tour). */
#pragma once

#include "pl-gl-view.h"
#include "pl-walk.h"
#include "pl-frame-ring.h"

G_BEGIN_DECLS

#define DEFAULT_FOV   (70.0 * G_PI / 180.0)

struct _PlGlView {
  GtkGLArea     parent_instance;

  PlDocument   *doc;
  gulong        changed_id;
  PlRenderer   *renderer;
  guint         renderer_generation;
  PlRenderOptions options;
  gboolean      options_dirty;
  GArray       *pending_objects;   /* guint: model blocks to re-upload */
  GArray       *pending_doors;
  GArray       *pending_frames;    /* PlGlFrame: rendered, not yet handed to "frame" */
  guint         frames_idle;

  PlCullMethod  method;
  char         *tool;
  gboolean      benchmark;         /* glFinish() after each frame, timed */
  char         *gl_renderer;
  PlVisibleSet  set;
  gboolean      have_set;
  PlGlFrame     frame;
  guint         frame_count;
  gint64        last_frame_us;

  /* Read-back for a window drawn in software (pl-gl-view-readback.c). */
  gboolean      readback;          /* read each frame back after rendering it */
  gboolean      readback_allowed;  /* pl_gl_view_set_read_back() */
  PlFrameRing  *readback_ring;
  cairo_surface_t *readback_image; /* the last frame read back (in the ring); NULL: none */

  /* Camera */
  PlWalker      walker;
  gboolean      placed;
  double        yaw, pitch, fov;
  PlVec3        tour_eye;          /* the eye while the tour plays */

  /* Input */
  guint         keys;
  gboolean      running;
  guint         tick_id;
  gint64        last_tick_us;
  double        drag_yaw, drag_pitch;
  gboolean      dragged;

  /* Tour */
  gboolean      playing;
  gint64        tour_start_us;
  gint          tour_frame;
  double        tour_speed;        /* 1: real time */
};

/* Emitted and notified by pl-gl-view.c, which owns the signals and properties. */
void _pl_gl_view_emit_view_changed (PlGlView *self);
void _pl_gl_view_notify_playing    (PlGlView *self);
/* The camera moved or turned: render, and tell "view-changed" listeners. */
void _pl_gl_view_camera_changed    (PlGlView *self);
/* pl-gl-view-readback.c. TRUE when the window is drawn by GTK's cairo
 * renderer. read_back copies the frame just rendered (width × height device
 * pixels, the area's framebuffer) into the view's texture; drop forgets it
 * (nothing rendered); clear frees everything; append shows it, FALSE when
 * there is none to show. */
gboolean _pl_gl_view_window_is_software (PlGlView *self);
void     _pl_gl_view_read_back          (PlGlView *self, int width, int height);
void     _pl_gl_view_drop_read_back     (PlGlView *self);
void     _pl_gl_view_clear_read_back    (PlGlView *self);
gboolean _pl_gl_view_append_read_back   (PlGlView *self, GtkSnapshot *snapshot);

/* Adds the key, focus, drag, click and scroll controllers. */
void _pl_gl_view_init_input        (PlGlView *self);

G_END_DECLS
