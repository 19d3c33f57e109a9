# Engine modules, bottom-up (DESIGN.md §2): core, then the modules that sit on it.
add_subdirectory(core)
add_subdirectory(tire)
add_subdirectory(acoustics)
add_subdirectory(io)
add_subdirectory(structure)
add_subdirectory(pavement)
add_subdirectory(contact)
