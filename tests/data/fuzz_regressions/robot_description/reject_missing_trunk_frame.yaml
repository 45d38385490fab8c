trunk: no_such_frame
