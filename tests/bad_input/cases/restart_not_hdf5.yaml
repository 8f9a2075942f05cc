This text file is passed as --restart FILE: it is not an HDF5 checkpoint.
