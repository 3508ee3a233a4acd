scenario: "a\x1b[2Jb\x07"
