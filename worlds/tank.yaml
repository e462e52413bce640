# The default world: the arm's vehicle held fixed in a test tank, the panel aligned with the arm,
# still water. Every value not written here is the default of src/model/world_spec.hpp; this file
# states only what differs (nothing but its name).
name: tank
