"""What the tests share: reference laws and loops, FMU drivers, and the scenarios' Python
components; imported as ``support.<module>``."""
