postures: ../../../../../../../../dev/zero
