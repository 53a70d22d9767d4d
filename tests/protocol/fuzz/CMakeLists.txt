# placeholder until the fuzz target is added
