graspkit_manifest: 1
classes: &c [*c]
