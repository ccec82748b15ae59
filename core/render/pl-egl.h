/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-egl.h: headless OpenGL 3.3 core through EGL on Mesa's surfaceless
 * platform (llvmpipe where there is no GPU), and offscreen framebuffers.
 *
 * PlEglContext owns an EGL display connection and a 3.3 core context with no
 * surface; nothing needs an X server or a Wayland compositor. PlFramebuffer is
 * plain GL (an FBO with RGBA8 colour, depth 24 and optionally an R32UI id
 * attachment) and works in any current GL 3.3 context, including the one a
 * GtkGLArea makes current, so readback code is shared by the app, the tests
 * and the benchmark.
 *
 * Test binaries must never terminate the EGL display (PLATFORM.md: Mesa then
 * leaks from an unloaded module), so pl_egl_context_free() destroys the
 * context and releases the thread's binding but leaves the display
 * initialised; a later pl_egl_context_new() in the same process reuses it. */
#pragma once

#include <glib.h>

G_BEGIN_DECLS

#define PL_EGL_ERROR (pl_egl_error_quark ())
GQuark pl_egl_error_quark (void);

typedef enum {
  PL_EGL_ERROR_NO_PLATFORM,    /* no EGL, or no EGL_MESA_platform_surfaceless */
  PL_EGL_ERROR_DISPLAY,        /* eglGetPlatformDisplayEXT / eglInitialize failed */
  PL_EGL_ERROR_CONFIG,         /* no suitable config */
  PL_EGL_ERROR_CONTEXT,        /* no OpenGL 3.3 core context */
  PL_EGL_ERROR_FRAMEBUFFER,    /* FBO incomplete or size out of range */
} PlEglError;

typedef struct _PlEglContext PlEglContext;

/* Creates a surfaceless OpenGL 3.3 core context and makes it current on the
 * calling thread. Returns NULL with an error (never aborts) when EGL, the
 * surfaceless platform or GL 3.3 core is unavailable; tests turn that error
 * into a skip. Free with pl_egl_context_free(). */
PlEglContext *pl_egl_context_new          (GError **error);
/* Destroys the context (current or not); never calls eglTerminate. NULL is a no-op. */
void          pl_egl_context_free         (PlEglContext *ctx);
/* Makes ctx current on the calling thread (no surface). */
gboolean      pl_egl_context_make_current (PlEglContext *ctx, GError **error);
/* GL_RENDERER of the context, for reports ("llvmpipe (LLVM 15.0.6, 256 bits)"). */
const char   *pl_egl_context_get_renderer (PlEglContext *ctx);
G_DEFINE_AUTOPTR_CLEANUP_FUNC (PlEglContext, pl_egl_context_free)

typedef enum {
  PL_FRAMEBUFFER_COLOR = 1 << 0,   /* RGBA8 colour attachment 0 */
  PL_FRAMEBUFFER_ID    = 1 << 1,   /* R32UI id attachment (attachment 1 with COLOR, else 0) */
} PlFramebufferFlags;

typedef struct _PlFramebuffer PlFramebuffer;

/* An FBO of width × height (1 .. GL_MAX_RENDERBUFFER_SIZE) with a 24-bit depth
 * buffer and the attachments in `flags` (at least one). Needs a current GL
 * 3.3 context; the FBO belongs to that context. Leaves the previous
 * framebuffer binding in place. */
PlFramebuffer *pl_framebuffer_new         (guint width, guint height, PlFramebufferFlags flags,
                                           GError **error);
/* Deletes the GL objects; the owning context must be current. NULL is a no-op. */
void           pl_framebuffer_free        (PlFramebuffer *fb);
/* Reallocates the attachments at a new size (no-op when unchanged). */
gboolean       pl_framebuffer_resize      (PlFramebuffer *fb, guint width, guint height, GError **error);
guint          pl_framebuffer_get_width   (const PlFramebuffer *fb);
guint          pl_framebuffer_get_height  (const PlFramebuffer *fb);
PlFramebufferFlags pl_framebuffer_get_flags (const PlFramebuffer *fb);
/* The GL name of the FBO, to bind or to blit from. */
guint          pl_framebuffer_get_gl_name (const PlFramebuffer *fb);
/* Binds the FBO as GL_FRAMEBUFFER with every attachment it has as a draw
 * buffer (colour at location 0, id at location 1 when both exist) and sets
 * the viewport to the whole FBO. */
void           pl_framebuffer_bind        (PlFramebuffer *fb);
/* Reads the colour attachment into `rgba` (width × height × 4 bytes), TOP row
 * first (image order, unlike GL). Works whatever framebuffer is bound and
 * restores the previous read binding. FALSE when the FBO has no colour. */
gboolean       pl_framebuffer_read_rgba   (PlFramebuffer *fb, guint8 *rgba);
/* Reads the id attachment into `ids` (width × height values), top row first.
 * FALSE when the FBO has no id attachment. */
gboolean       pl_framebuffer_read_ids    (PlFramebuffer *fb, guint32 *ids);
G_DEFINE_AUTOPTR_CLEANUP_FUNC (PlFramebuffer, pl_framebuffer_free)

/* Writes tightly packed RGBA8 (top row first) as a binary PPM (alpha dropped),
 * for debugging output from tests and the benchmark. */
gboolean       pl_write_ppm               (const char *path, const guint8 *rgba, guint width,
                                           guint height, GError **error);

G_END_DECLS
