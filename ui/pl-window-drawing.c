/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-window-drawing.c: how GTK draws the application's windows.
 *
 * GTK 4.8 on X11 cannot redraw part of a window with Mesa's software GL:
 * neither GLX nor EGL report a buffer age there, so its GL renderer
 * repaints the whole window on every frame, and on a software rasterizer
 * every pixel of it costs (a 2311×766 window with the plan, the 3D view
 * and the side panel took 12–15 ms a frame beyond the 3D view's own work).
 * GTK's cairo renderer redraws only what changed, with pixman, and lets the
 * X server copy it out; the 3D view still renders with GL and hands its
 * frame over as an image (pl-gl-view-readback.c). So on a software GL the
 * windows are drawn with cairo, unless the "window-drawing" setting or
 * GSK_RENDERER in the environment says otherwise. */
#define G_LOG_DOMAIN "portolan"
#include "config.h"

#include <string.h>
#include <epoxy/gl.h>

#include "pl-application.h"

/* TRUE when the display's GL is a software rasterizer; `name` gets the GL
 * renderer's name (NULL when there is no GL: GTK then draws with cairo by
 * itself). */
static gboolean
gl_is_software (GdkDisplay *display, char **name)
{
  g_autoptr (GError) error = NULL;
  g_autoptr (GdkGLContext) context = gdk_display_create_gl_context (display, &error);
  *name = NULL;
  if (context == NULL || !gdk_gl_context_realize (context, &error))
    return FALSE;
  gdk_gl_context_make_current (context);
  const char *renderer = (const char *) glGetString (GL_RENDERER);
  *name = g_strdup (renderer);
  gdk_gl_context_clear_current ();
  static const char *const software[] = { "llvmpipe", "softpipe", "swrast", "Software Rasterizer" };
  for (guint i = 0; renderer != NULL && i < G_N_ELEMENTS (software); i++)
    if (strstr (renderer, software[i]) != NULL)
      return TRUE;
  return FALSE;
}

void
pl_choose_window_drawing (GSettings *settings)
{
  /* GTK reads GSK_RENDERER once, when it makes the first window's
   * renderer: this must run before any window is realized. */
  if (g_getenv ("GSK_RENDERER") != NULL)
    return;
  g_autofree char *choice = g_settings_get_string (settings, "window-drawing");
  gboolean software = g_strcmp0 (choice, "software") == 0;
  if (g_strcmp0 (choice, "automatic") == 0)
    {
      GdkDisplay *display = gdk_display_get_default ();
      g_autofree char *gl = NULL;
      software = display != NULL && gl_is_software (display, &gl);
      g_debug ("GL renderer %s: windows drawn with %s", gl ? gl : "(none)", software ? "cairo" : "GL");
    }
  if (software)
    g_setenv ("GSK_RENDERER", "cairo", FALSE);
}
