<?xml version="1.0"?>
<!-- RCAM thruster: thrust passed through from the engine, along the thruster's axis. -->
<direct name="rcam_direct">
</direct>
