/* SPDX-License-Identifier: GPL-3.0-or-later */
#define G_LOG_DOMAIN "pl-catalog-panel"
#include "config.h"

#include <string.h>
#include <glib/gi18n.h>

#include "pl-catalog-panel.h"
#include "pl-follow.h"

struct _PlCatalogPanel {
  GtkWidget   parent_instance;
  PlDocument *doc;
  PlCatalog  *catalog;      /* the catalog the rows were made from */
  GtkWidget  *search;
  GtkWidget  *list;
  GtkWidget  *selection_box;
  GtkWidget  *selection_label;
};

G_DEFINE_FINAL_TYPE (PlCatalogPanel, pl_catalog_panel, GTK_TYPE_WIDGET)

/* The catalog's names with their translatable labels; a type missing here
 * shows its English label. */
static const struct { const char *name; const char *label; } type_labels[] = {
  { "desk", NC_("furniture", "Desk") },
  { "office-chair", NC_("furniture", "Office chair") },
  { "chair", NC_("furniture", "Chair") },
  { "table", NC_("furniture", "Meeting table") },
  { "bookshelf", NC_("furniture", "Bookshelf") },
  { "filing-cabinet", NC_("furniture", "Filing cabinet") },
  { "sofa", NC_("furniture", "Sofa") },
  { "bed", NC_("furniture", "Bed") },
  { "computer", NC_("furniture", "Computer") },
  { "plant", NC_("furniture", "Plant") },
  { "floor-lamp", NC_("furniture", "Floor lamp") },
  { "whiteboard", NC_("furniture", "Whiteboard") },
  { "lab-bench", NC_("furniture", "Lab bench") },
  { "locker", NC_("furniture", "Locker") },
  { "cabinet", NC_("furniture", "Cabinet") },
  { "coat-rack", NC_("furniture", "Coat rack") },
  { "bin", NC_("furniture", "Waste bin") },
  { "printer", NC_("furniture", "Printer") },
  { "staircase", NC_("furniture", "Staircase") },
  { "armchair", NC_("furniture", "Armchair") },
  { "coffee-table", NC_("furniture", "Coffee table") },
  { "desk-lamp", NC_("furniture", "Desk lamp") },
};

const char *
pl_catalog_panel_type_label (const PlFurnitureType *type)
{
  for (guint i = 0; i < G_N_ELEMENTS (type_labels); i++)
    if (g_strcmp0 (type->name, type_labels[i].name) == 0)
      return g_dpgettext2 (GETTEXT_PACKAGE, "furniture", type_labels[i].label);
  return type->label;
}

static void
update_selection (PlCatalogPanel *self)
{
  PlScene *scene = self->doc ? pl_document_get_scene (self->doc) : NULL;
  gint selected = self->doc ? pl_document_get_selected (self->doc) : -1;
  if (scene == NULL || selected < 0 || (guint) selected >= scene->objects.n)
    {
      gtk_label_set_label (GTK_LABEL (self->selection_label), _("Nothing selected: click a piece in the 3D view."));
      gtk_widget_set_sensitive (self->selection_box, FALSE);
      return;
    }
  const PlObject *o = &scene->objects.v[selected];
  const char *label = pl_catalog_panel_type_label (pl_catalog_get (scene->catalog, o->type));
  g_autofree char *text = g_strdup_printf (_("%s at %.2f, %.2f (object %d)"), label, o->position.x, o->position.y,
                                           selected);
  gtk_label_set_label (GTK_LABEL (self->selection_label), text);
  gtk_widget_set_sensitive (self->selection_box, TRUE);
}

static void
free_name (gpointer data, GClosure *closure)
{
  g_free (data);
}

static GdkContentProvider *
on_drag_prepare (GtkDragSource *source, double x, double y, gpointer data)
{
  return gdk_content_provider_new_typed (G_TYPE_STRING, data);
}

static GtkWidget *
make_row (const PlFurnitureType *t)
{
  GtkWidget *row = gtk_list_box_row_new ();
  GtkWidget *box = gtk_box_new (GTK_ORIENTATION_HORIZONTAL, 6);
  gtk_widget_set_margin_start (box, 6);
  GtkWidget *label = gtk_label_new (pl_catalog_panel_type_label (t));
  gtk_widget_set_hexpand (label, TRUE);
  gtk_label_set_xalign (GTK_LABEL (label), 0);
  gtk_box_append (GTK_BOX (box), label);
  GtkWidget *add = gtk_button_new_from_icon_name ("list-add-symbolic");
  gtk_widget_add_css_class (add, "flat");
  gtk_actionable_set_action_name (GTK_ACTIONABLE (add), "win.add-in-front");
  gtk_actionable_set_action_target_value (GTK_ACTIONABLE (add), g_variant_new_string (t->name));
  g_autofree char *tip = g_strdup_printf (_("Add in front of you: %s"), pl_catalog_panel_type_label (t));
  gtk_widget_set_tooltip_text (add, tip);
  gtk_accessible_update_property (GTK_ACCESSIBLE (add), GTK_ACCESSIBLE_PROPERTY_LABEL, tip, -1);
  gtk_box_append (GTK_BOX (box), add);
  gtk_list_box_row_set_child (GTK_LIST_BOX_ROW (row), box);
  g_object_set_data_full (G_OBJECT (row), "type-name", g_strdup (t->name), g_free);
  g_object_set_data_full (G_OBJECT (row), "type-label", g_utf8_casefold (pl_catalog_panel_type_label (t), -1), g_free);

  GtkDragSource *drag = gtk_drag_source_new ();
  gtk_drag_source_set_actions (drag, GDK_ACTION_COPY);
  g_signal_connect_data (drag, "prepare", G_CALLBACK (on_drag_prepare), g_strdup (t->name),
                         free_name, 0);
  gtk_widget_add_controller (row, GTK_EVENT_CONTROLLER (drag));
  return row;
}

static void
fill_list (PlCatalogPanel *self, PlCatalog *catalog)
{
  if (catalog == self->catalog)
    return;
  GtkWidget *child;
  while ((child = gtk_widget_get_first_child (self->list)) != NULL)
    gtk_list_box_remove (GTK_LIST_BOX (self->list), child);
  self->catalog = catalog;
  if (catalog == NULL)
    return;
  for (guint i = 0; i < pl_catalog_n_types (catalog); i++)
    {
      const PlFurnitureType *t = pl_catalog_get (catalog, i);
      /* Stairs come with the building; they are not furniture to add. */
      if (g_strcmp0 (t->name, "staircase") != 0)
        gtk_list_box_append (GTK_LIST_BOX (self->list), make_row (t));
    }
}

static void
on_row_activated (GtkListBox *list, GtkListBoxRow *row, gpointer data)
{
  const char *name = g_object_get_data (G_OBJECT (row), "type-name");
  gtk_widget_activate_action (GTK_WIDGET (list), "win.add-in-front", "s", name);
}

static gboolean
filter_row (GtkListBoxRow *row, gpointer data)
{
  PlCatalogPanel *self = data;
  const char *text = gtk_editable_get_text (GTK_EDITABLE (self->search));
  if (text == NULL || text[0] == '\0')
    return TRUE;
  g_autofree char *needle = g_utf8_casefold (text, -1);
  return strstr (g_object_get_data (G_OBJECT (row), "type-label"), needle) != NULL;
}

static void
on_search_changed (GtkSearchEntry *entry, gpointer data)
{
  gtk_list_box_invalidate_filter (GTK_LIST_BOX (PL_CATALOG_PANEL (data)->list));
}

static void
on_document_changed (PlDocument *doc, guint flags, gpointer changes, gpointer data)
{
  PlCatalogPanel *self = data;
  PlScene *scene = pl_document_get_scene (doc);
  if (flags & PL_DOCUMENT_SCENE)
    fill_list (self, scene ? scene->catalog : NULL);
  update_selection (self);
}

static void
on_selected (GObject *doc, GParamSpec *pspec, gpointer data)
{
  update_selection (PL_CATALOG_PANEL (data));
}

void
pl_catalog_panel_set_document (PlCatalogPanel *self, PlDocument *doc)
{
  if (!pl_follow (self, (gpointer *) &self->doc, doc, "changed", G_CALLBACK (on_document_changed),
                  "notify::selected", G_CALLBACK (on_selected), NULL))
    return;
  if (doc)
    {
      PlScene *scene = pl_document_get_scene (doc);
      fill_list (self, scene ? scene->catalog : NULL);
    }
  update_selection (self);
}

static GtkWidget *
heading (const char *text)
{
  GtkWidget *l = gtk_label_new (text);
  gtk_label_set_xalign (GTK_LABEL (l), 0);
  gtk_widget_add_css_class (l, "heading");
  return l;
}

static GtkWidget *
icon_button (const char *icon, const char *tooltip, const char *action, GVariant *target)
{
  GtkWidget *b = gtk_button_new_from_icon_name (icon);
  gtk_widget_set_tooltip_text (b, tooltip);
  gtk_accessible_update_property (GTK_ACCESSIBLE (b), GTK_ACCESSIBLE_PROPERTY_LABEL, tooltip, -1);
  gtk_actionable_set_action_name (GTK_ACTIONABLE (b), action);
  if (target)
    gtk_actionable_set_action_target_value (GTK_ACTIONABLE (b), target);
  return b;
}

static void
pl_catalog_panel_dispose (GObject *object)
{
  PlCatalogPanel *self = PL_CATALOG_PANEL (object);
  GtkWidget *child;
  if (self->doc)
    g_signal_handlers_disconnect_by_data (self->doc, self);
  g_clear_object (&self->doc);
  while ((child = gtk_widget_get_first_child (GTK_WIDGET (self))) != NULL)
    gtk_widget_unparent (child);
  G_OBJECT_CLASS (pl_catalog_panel_parent_class)->dispose (object);
}

static void
pl_catalog_panel_class_init (PlCatalogPanelClass *klass)
{
  GObjectClass *object_class = G_OBJECT_CLASS (klass);
  GtkWidgetClass *widget_class = GTK_WIDGET_CLASS (klass);
  object_class->dispose = pl_catalog_panel_dispose;
  gtk_widget_class_set_layout_manager_type (widget_class, GTK_TYPE_BOX_LAYOUT);
  gtk_widget_class_set_css_name (widget_class, "plcatalogpanel");
}

static void
pl_catalog_panel_init (PlCatalogPanel *self)
{
  GtkWidget *widget = GTK_WIDGET (self);
  GtkLayoutManager *layout = gtk_widget_get_layout_manager (widget);
  gtk_orientable_set_orientation (GTK_ORIENTABLE (layout), GTK_ORIENTATION_VERTICAL);
  gtk_box_layout_set_spacing (GTK_BOX_LAYOUT (layout), 6);

  /* The selection first: it is what R, Shift+R and Delete act on. */
  gtk_widget_set_parent (heading (_("Selection")), widget);
  self->selection_label = gtk_label_new (NULL);
  gtk_label_set_xalign (GTK_LABEL (self->selection_label), 0);
  gtk_label_set_wrap (GTK_LABEL (self->selection_label), TRUE);
  gtk_widget_set_parent (self->selection_label, widget);
  self->selection_box = gtk_box_new (GTK_ORIENTATION_HORIZONTAL, 6);
  gtk_box_append (GTK_BOX (self->selection_box),
                  icon_button ("object-rotate-left-symbolic", _("Turn left (R)"), "win.rotate-selected",
                               g_variant_new_double (G_PI / 12)));
  gtk_box_append (GTK_BOX (self->selection_box),
                  icon_button ("object-rotate-right-symbolic", _("Turn right (Shift+R)"), "win.rotate-selected",
                               g_variant_new_double (-G_PI / 12)));
  GtkWidget *del = icon_button ("user-trash-symbolic", _("Delete (Delete)"), "win.delete-selected", NULL);
  gtk_widget_add_css_class (del, "destructive-action");
  gtk_box_append (GTK_BOX (self->selection_box), del);
  gtk_widget_set_parent (self->selection_box, widget);

  GtkWidget *furniture = heading (_("Furniture"));
  gtk_widget_set_margin_top (furniture, 6);
  gtk_widget_set_parent (furniture, widget);
  self->search = gtk_search_entry_new ();
  g_object_set (self->search, "placeholder-text", _("Search furniture"), NULL);
  gtk_accessible_update_property (GTK_ACCESSIBLE (self->search), GTK_ACCESSIBLE_PROPERTY_LABEL,
                                  _("Search furniture"), -1);
  g_signal_connect (self->search, "search-changed", G_CALLBACK (on_search_changed), self);
  gtk_widget_set_parent (self->search, widget);

  GtkWidget *scrolled = gtk_scrolled_window_new ();
  gtk_scrolled_window_set_policy (GTK_SCROLLED_WINDOW (scrolled), GTK_POLICY_NEVER, GTK_POLICY_AUTOMATIC);
  gtk_widget_set_vexpand (scrolled, TRUE);
  /* Room for several rows even when the side panel above is tall. */
  gtk_scrolled_window_set_min_content_height (GTK_SCROLLED_WINDOW (scrolled), 220);
  gtk_scrolled_window_set_has_frame (GTK_SCROLLED_WINDOW (scrolled), TRUE);
  self->list = gtk_list_box_new ();
  gtk_list_box_set_selection_mode (GTK_LIST_BOX (self->list), GTK_SELECTION_NONE);
  gtk_list_box_set_activate_on_single_click (GTK_LIST_BOX (self->list), FALSE);
  gtk_list_box_set_filter_func (GTK_LIST_BOX (self->list), filter_row, self, NULL);
  gtk_accessible_update_property (GTK_ACCESSIBLE (self->list), GTK_ACCESSIBLE_PROPERTY_LABEL,
                                  _("Furniture catalog"), -1);
  g_signal_connect (self->list, "row-activated", G_CALLBACK (on_row_activated), self);
  gtk_scrolled_window_set_child (GTK_SCROLLED_WINDOW (scrolled), self->list);
  gtk_widget_set_parent (scrolled, widget);
  update_selection (self);
}

GtkWidget *
pl_catalog_panel_new (void)
{
  return g_object_new (PL_TYPE_CATALOG_PANEL, NULL);
}
