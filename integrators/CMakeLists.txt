# Time integration (IDAS index-3 / index-2 GGL) and static equilibrium arrive with issues #4–#5;
# nothing is built here yet.
