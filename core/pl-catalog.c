/* SPDX-License-Identifier: GPL-3.0-or-later */
#define G_LOG_DOMAIN "pl-catalog"
#include "config.h"

#include <string.h>

#include "pl-catalog.h"
#include "pl-furniture.h"

struct _PlCatalog {
  gatomicrefcount  ref;
  PlFurnitureType *types;
  guint            n_types;
};

PlCatalog *
pl_catalog_new (void)
{
  guint n;
  const PlFurnitureSpec *specs = pl_furniture_specs (&n);
  PlCatalog *c = g_new0 (PlCatalog, 1);
  g_atomic_ref_count_init (&c->ref);
  c->types = g_new0 (PlFurnitureType, n);
  c->n_types = n;
  for (guint i = 0; i < n; i++)
    {
      c->types[i].name = specs[i].name;
      c->types[i].label = specs[i].label;
      specs[i].build (&c->types[i]);
    }
  return c;
}

PlCatalog *
pl_catalog_ref (PlCatalog *c)
{
  g_atomic_ref_count_inc (&c->ref);
  return c;
}

void
pl_catalog_unref (PlCatalog *c)
{
  if (c == NULL || !g_atomic_ref_count_dec (&c->ref))
    return;
  for (guint i = 0; i < c->n_types; i++)
    pl_mesh_clear (&c->types[i].mesh);
  g_free (c->types);
  g_free (c);
}

guint
pl_catalog_n_types (const PlCatalog *c)
{
  return c->n_types;
}

const PlFurnitureType *
pl_catalog_get (const PlCatalog *c, guint type)
{
  g_return_val_if_fail (type < c->n_types, NULL);
  return &c->types[type];
}

gboolean
pl_catalog_lookup (const PlCatalog *c, const char *name, guint *type)
{
  g_return_val_if_fail (c != NULL && name != NULL, FALSE);
  for (guint i = 0; i < c->n_types; i++)
    if (strcmp (c->types[i].name, name) == 0)
      {
        if (type)
          *type = i;
        return TRUE;
      }
  return FALSE;
}
