# Programs for users (not examples): the bezmesh command line.
add_subdirectory(bezmesh)
