loop: &a [*a]
