# framework unit tests come here
