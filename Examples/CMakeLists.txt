# Examples: being written
