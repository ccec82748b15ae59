/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-follow.c: following a source object's signals (pl-follow.h). */
#define G_LOG_DOMAIN "portolan"
#include "config.h"

#include "pl-follow.h"

gboolean
pl_follow (gpointer owner, gpointer *slot, gpointer source, ...)
{
  if (*slot == source)
    return FALSE;
  if (*slot != NULL)
    g_signal_handlers_disconnect_by_data (*slot, owner);
  g_set_object ((GObject **) slot, source);
  if (source == NULL)
    return TRUE;
  va_list args;
  va_start (args, source);
  const char *signal;
  while ((signal = va_arg (args, const char *)) != NULL)
    {
      GCallback handler = va_arg (args, GCallback);
      g_signal_connect_object (source, signal, handler, owner, 0);
    }
  va_end (args);
  return TRUE;
}
