"""The models of the exam: each robot or mechanism once, with its data as arguments.

The topic modules (:mod:`robotics1.rotations`, :mod:`robotics1.transforms`,
:mod:`robotics1.dh`, :mod:`robotics1.workspace`,
:mod:`robotics1.transmission`) know no particular robot; a model module
builds one from them, with its data as arguments (the exam's data are in
the exercises' specifications, :mod:`robotics1.exam`, and their data file):

* :mod:`robotics1.models.rolling_cylinder`: the pose of the rolling cylinder (Exercise 2);
* :mod:`robotics1.models.ppr_robot`: the planar PPR robot, its DH chain, joint
  ranges and joint <-> (u, v, phi) workspace map (Exercise 3);
* :mod:`robotics1.models.gear_train`: the gear train with its encoder (Exercise 4);
* :mod:`robotics1.models.rppr_robot`: the spatial RPPR robot, classified
  inverse kinematics, Jacobian and workspace (Exercise 5).
"""
