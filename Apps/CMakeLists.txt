# Programs for users (not examples): the bezmesh command line, and the outputs of a run
# folder that it shares with the examples.
add_subdirectory(Outputs)
add_subdirectory(bezmesh)
