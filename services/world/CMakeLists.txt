viewplan_add_service(world)
