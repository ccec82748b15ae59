/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-catalog-panel.h: the furniture catalog and the selected piece.
 *
 * Each catalog type is a row: activating it (or its Add button) activates
 * win.add-in-front with the type's name, which puts the piece down in front
 * of the viewer. Rows are drag sources of the type name (a string), for
 * views that accept drops. Below, the selected piece with Turn and Delete. */
#pragma once

#include <gtk/gtk.h>

#include "pl-document.h"
#include "pl-catalog.h"

G_BEGIN_DECLS

#define PL_TYPE_CATALOG_PANEL (pl_catalog_panel_get_type ())
G_DECLARE_FINAL_TYPE (PlCatalogPanel, pl_catalog_panel, PL, CATALOG_PANEL, GtkWidget)

GtkWidget  *pl_catalog_panel_new          (void);
void        pl_catalog_panel_set_document (PlCatalogPanel *panel, PlDocument *doc);
/* The translated display name of a furniture type. */
const char *pl_catalog_panel_type_label   (const PlFurnitureType *type);

G_END_DECLS
