<?xml version="1.0"?>
<!-- Aerosonde thruster: thrust passed through from the engine along the body x axis. -->
<direct name="aerosonde_direct">
</direct>
