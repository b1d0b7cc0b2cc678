// Being written (relation engineer).
