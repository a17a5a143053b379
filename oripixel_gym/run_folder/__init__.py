"""What every long run keeps in its folder: the lock that admits one writer (:mod:`.lock`)."""
