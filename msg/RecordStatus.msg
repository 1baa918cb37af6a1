# bag_recorder's state, latched on `record_status`: producers start once they are listed in
# `listening` and leave once they are listed in `settled` (or `closed` is set).
string[] listening  # nodes whose recorded topics all have a connected publisher
string[] settled    # nodes whose final counts the bag holds
bool closed         # the bag is closed: nothing more is written
bool complete       # closed: every final count is in the bag
string report       # closed: the verdict line
