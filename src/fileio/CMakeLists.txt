# fileio: files written atomically (temporary beside the target, fsync, rename), alone, as a set committed
# together, or under a new name that replaces nothing; outputs checked against inputs by device and inode;
# regular files opened without blocking and read within bounds (whole or line by line); the desktop's
# settings and pictures folders. POSIX, std only.
quatview_module(fileio)
target_link_libraries(fileio PUBLIC error PRIVATE text)
