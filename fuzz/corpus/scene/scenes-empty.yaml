# Bad scene (test fixture): an empty file
