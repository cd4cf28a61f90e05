# Built-in phantom definitions, the icon, the desktop entry: installed from here. The
# programs find share/uscal beside their bin/ at run time (core/util/resource_paths.h); a
# build tree uses this folder, laid out the same way.

# Phantom definitions (formats.md 2.3), usable as `uscal simulate --phantom wire
# --phantom-def n-wire` (a name: the built-in file) and installed for the GUI.
set(USCAL_PHANTOM_DEFINITIONS
  ${CMAKE_CURRENT_SOURCE_DIR}/phantoms/three-wire.json
  ${CMAKE_CURRENT_SOURCE_DIR}/phantoms/n-wire.json
  ${CMAKE_CURRENT_SOURCE_DIR}/phantoms/n-wire-narrow.json)
install(FILES ${USCAL_PHANTOM_DEFINITIONS} DESTINATION share/uscal/phantoms)

# The icon (drawn in icons/uscal.svg, icons/uscal.png rendered from it): the studio's window
# icon from share/uscal/icons, and the desktop's from the hicolor theme.
install(FILES icons/uscal.svg icons/uscal.png DESTINATION share/uscal/icons)
install(FILES icons/uscal.svg DESTINATION share/icons/hicolor/scalable/apps)
install(FILES icons/uscal.png DESTINATION share/icons/hicolor/256x256/apps)
install(FILES uscal-studio.desktop DESTINATION share/applications)

# Demo data recipe: no generated binaries are stored. The demo scans of every phantom are
# simulated in-process by core/simulation/demo_scans.h (DemoScan(phantom), well under a
# second each); the contact sheets in docs/contact-sheets/ are remade by
# resources/demo/make_contact_sheets.sh (docs/simulation.md).
