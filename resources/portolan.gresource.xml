<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: GPL-3.0-or-later -->
<!-- The application's resources. Files are found in ui/ and resources/
     (resources/meson.build passes both as source directories). -->
<gresources>
  <gresource prefix="/org/portolan/Portolan">
    <file preprocess="xml-stripblanks" alias="ui/pl-window.ui">pl-window.ui</file>
    <file preprocess="xml-stripblanks" alias="ui/pl-preferences.ui">pl-preferences.ui</file>
    <file preprocess="xml-stripblanks" alias="ui/pl-shortcuts.ui">pl-shortcuts.ui</file>
    <file>style.css</file>
    <file preprocess="xml-stripblanks" alias="icons/scalable/apps/org.portolan.Portolan.svg">icons/hicolor/scalable/apps/org.portolan.Portolan.svg</file>
    <file preprocess="xml-stripblanks" alias="icons/symbolic/apps/org.portolan.Portolan-symbolic.svg">icons/hicolor/symbolic/apps/org.portolan.Portolan-symbolic.svg</file>
  </gresource>
</gresources>
