"""fbald: Python tooling around the ultrasonicDPMFoam CFD-DEM solver."""
