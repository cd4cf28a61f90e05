# Built-in phantom definitions, icons and default settings are installed from here.

# Phantom definitions (formats.md 2.3), usable as `uscal simulate --phantom wire
# --phantom-def resources/phantoms/n-wire.json` and installed for the GUI.
set(USCAL_PHANTOM_DEFINITIONS
  ${CMAKE_CURRENT_SOURCE_DIR}/phantoms/three-wire.json
  ${CMAKE_CURRENT_SOURCE_DIR}/phantoms/n-wire.json)
install(FILES ${USCAL_PHANTOM_DEFINITIONS} DESTINATION share/uscal/phantoms)

# Demo data recipe: no generated binaries are stored. The demo scans of every phantom are
# simulated in-process by core/simulation/demo_scans.h (DemoScan(phantom), well under a
# second each); the contact sheets in docs/contact-sheets/ are remade by
# resources/demo/make_contact_sheets.sh (docs/simulation.md).
