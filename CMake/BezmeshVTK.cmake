# VTK part: being written
