<?xml version="1.0"?>
<!-- Thruster of the turbofans: the engine model computes the thrust itself, applied along the
     thruster's axis at its location. -->
<direct name="direct">
</direct>
